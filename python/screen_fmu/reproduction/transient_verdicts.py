"""The verdicts on the paper's conclusions 1–4, from the transient and half-turn cases."""

from typing import NamedTuple

from screen_fmu import paper


class Verdict(NamedTuple):
    """A conclusion judged: yes, partly, no or not run; the numbers in words; the ordering
    statements this run's numbers decide, by name (None: not decided)."""

    verdict: str
    text: str
    checks: dict


def graded(decided):
    """yes: every decided check holds; partly: some do; no: none does; not run: none decided."""
    return "yes" if decided and all(decided) else ("partly" if any(decided) else ("no" if decided else "not run"))


def strict(decided):
    """yes: every decided check holds; no: one does not; not run: none decided."""
    return "yes" if decided and all(decided) else ("no" if decided else "not run")


def verdicts(found):
    """Conclusions 1–4 by number: a `Verdict` (verdict, text, checks) where checks are the ordering
    statements the numbers of this run can decide (None when the run has not the cases)."""
    return {
        1: coasting_above_start_up(found.transient),
        2: feed_lowers_y(found.transient),
        3: feed_prolongs_coasting(found.transient),
        4: half_turn_independent_of_feed(found),
    }


def coasting_above_start_up(tr):
    """Conclusion 1: amplitudes usually higher in coasting than in start-up, with or without feed."""
    pairs = [(m, f, q) for (m, f) in tr for q in ("x", "y", "alpha")]
    higher = [
        (m, f, q) for (m, f, q) in pairs if tr[(m, f)][f"{q}_coasting"]["mean"] > tr[(m, f)][f"{q}_start_up"]["mean"]
    ]
    paper_pairs = [(m, f, q) for m in paper.UNBALANCES for f in paper.FEEDS for q in ("x", "y", "alpha")]
    paper_higher = [
        (m, f, q) for m, f, q in paper_pairs if paper.value(m, f, f"{q}_coast") > paper.value(m, f, f"{q}_start")
    ]
    fed = [p for p in pairs if p[1] > 0.01]
    fed_higher = [p for p in higher if p[1] > 0.01]
    ok1 = bool(pairs) and len(higher) >= 2 / 3 * len(pairs) and (not fed or len(fed_higher) >= 2 / 3 * len(fed))
    lower = ", ".join(f"{q} at {m:.0f} kg/{100 * f:.0f} %" for (m, f, q) in pairs if (m, f, q) not in higher) or "none"
    return Verdict(
        "yes" if ok1 else "no",
        f"coasting maximum above the start-up maximum in {len(higher)} of {len(pairs)} (case, direction) pairs "
        f"({len(fed_higher)} of {len(fed)} with feed); the paper: {len(paper_higher)} of {len(paper_pairs)}. "
        f"Exceptions: {lower}.",
        {"coasting above start-up in most pairs": ok1 if pairs else None},
    )


def feed_lowers_y(tr):
    """Conclusion 2: feed lowers the y maxima of the transient resonance, up to 2x in coasting."""
    parts, checks2 = [], []
    for m in paper.UNBALANCES:
        if (m, 0.001) in tr and (m, 0.4) in tr:
            y0 = tr[(m, 0.001)]["y_coasting"]["mean"]
            fed_y = {f: tr[(m, f)]["y_coasting"]["mean"] for f in paper.FEEDS[1:] if (m, f) in tr}
            below = all(v < y0 for v in fed_y.values())
            checks2.append(below)
            ratio = y0 / tr[(m, 0.4)]["y_coasting"]["mean"]
            ratio_s = tr[(m, 0.001)]["y_start_up"]["mean"] / tr[(m, 0.4)]["y_start_up"]["mean"]
            pr = paper.value(m, 0.001, "y_coast") / paper.value(m, 0.4, "y_coast")
            prs = paper.value(m, 0.001, "y_start") / paper.value(m, 0.4, "y_start")
            parts.append(
                f"{m:.0f} kg: y_max in coasting falls from {1e3 * y0:.1f} mm (no feed) to "
                f"{1e3 * tr[(m, 0.4)]['y_coasting']['mean']:.1f} mm at 40 %, a factor {ratio:.2f} (paper {pr:.2f}); "
                f"every fed case below the unfed one: {'yes' if below else 'no'}; "
                f"start-up factor {ratio_s:.2f} (paper {prs:.2f})"
            )
    ok2 = bool(checks2) and all(checks2)
    return Verdict(
        strict(checks2), "; ".join(parts) + ".", {"fed coasting y_max below unfed": ok2 if checks2 else None}
    )


def feed_prolongs_coasting(tr):
    """Conclusion 3: x and alpha not explicitly influenced; coasting prolonged by the feed."""
    parts, longer = [], []
    for m in paper.UNBALANCES:
        if (m, 0.001) in tr and (m, 0.4) in tr:
            t0, t4 = tr[(m, 0.001)]["coasting_time"], tr[(m, 0.4)]["coasting_time"]
            spread = max(t0["std"], t4["std"])
            longer.append(t4["mean"] - t0["mean"] > 2 * spread)
            ts = ", ".join(f"{tr[(m, f)]['coasting_time']['mean']:.1f}" for f in paper.FEEDS if (m, f) in tr)
            pts = ", ".join(f"{paper.value(m, f, 't_coast'):.1f}" for f in paper.FEEDS)
            xs = [tr[(m, f)]["x_coasting"]["mean"] for f in paper.FEEDS if (m, f) in tr]
            als = [tr[(m, f)]["alpha_coasting"]["mean"] for f in paper.FEEDS if (m, f) in tr]
            parts.append(
                f"{m:.0f} kg: coasting time over feed 0–40 % {ts} s "
                f"(paper {pts} s; ensemble std up to {spread:.1f} s); "
                f"x_max in coasting spans {1e3 * min(xs):.1f}–{1e3 * max(xs):.1f} mm, alpha_max "
                f"{1e3 * min(als):.1f}–{1e3 * max(als):.1f} mrad over the feeds"
            )
    ok3 = bool(longer) and all(longer)
    checks3 = {"40 % coasts longer than 0 % by more than twice the scatter": ok3 if longer else None}
    return Verdict(graded(longer), "; ".join(parts) + ".", checks3)


def half_turn_independent_of_feed(found):
    """Conclusion 4: feed does not visibly change the first half-turn moment."""
    ht = found.half_turn
    parts, flat = [], []
    for m in paper.UNBALANCES:
        for resistance in (False, True):
            vals = [ht[(m, f, resistance)] for f in paper.FEEDS if (m, f, resistance) in ht]
            if len(vals) > 1:
                flat.append(max(vals) - min(vals) <= 0.05)
                parts.append(
                    f"{m:.0f} kg, M_r = {paper.M_R_INCREASED[m] if resistance else 0:g} N·m: "
                    f"{min(vals):.2f}–{max(vals):.2f} N·m over the feeds (spread {max(vals) - min(vals):.3f})"
                )
    pair = found.half_turn_pair
    if pair is not None:
        flat.append(pair["ok"])
        parts.append(pair["text"])
    ok4 = bool(flat) and all(flat)
    checks4 = {"half-turn moment independent of the feed (within 0.05 N·m)": ok4 if flat else None}
    return Verdict(strict(flat), "; ".join(parts) + ". The paper: spread 0.01 N·m.", checks4)
