"""The first half-turn (the paper's Table 3): the smallest constant moment in the drive's sense
that lifts the unbalance over the top from the rest state, without and with the increased
resistance M_r. On the reduced set, the moment found at 40 % feed is also tried at 0 % feed."""

from dataclasses import replace

from screen_fmu import paper
from screen_fmu.reproduction.numbers import fmt, pct, rel
from screen_fmu.reproduction.plan import Spec, half_turn_spec, key

RIGID_BASE = 0.7246  # docs/model.md: the first half-turn's moment on a rigid base, over m_n·g·e
PAIR_STEP = 0.05  # N·m either side of the 40 % feed's moment, tried at 0 % feed (reduced set)


def plan(ctx):
    if ctx.reduced:
        return [half_turn_spec(11.0, 0.4, True)]
    return [half_turn_spec(m, f, r) for m in paper.UNBALANCES for f in paper.FEEDS for r in (False, True)]


def pair(ctx, m_min):
    """The 40 % feed's moment ± PAIR_STEP tried at 0 % feed: (fails below and succeeds above, text)."""
    m_r = paper.M_R_INCREASED[11.0]
    trial = Spec.of("half_turn_trial", 11.0, 0.001, {"params": {"M_r": m_r}})
    lo, hi = (replace(trial, moment=m_min + d) for d in (-PAIR_STEP, PAIR_STEP))
    ctx.runner.run([lo, hi], "half-turn at 0 % feed")
    below, above = ctx.results[key(lo)], ctx.results[key(hi)]
    return {
        "ok": bool((not below) and above),
        "text": (
            f"11 kg, M_r = {m_r:g} N·m: the 40 % feed's minimal moment {m_min:.2f} N·m, tried at 0 % feed: "
            f"{m_min - PAIR_STEP:.2f} N·m {'fails' if not below else 'succeeds'}, "
            f"{m_min + PAIR_STEP:.2f} N·m {'succeeds' if above else 'fails'}"
        ),
    }


def section(ctx):
    """Table 3 against the paper's; records the moments in ctx.found.half_turn by (m_n, feed,
    resistance) and, on the reduced set, the pair in ctx.found.half_turn_pair."""
    found = {}
    for m in paper.UNBALANCES:
        for f in paper.FEEDS:
            for resistance in (False, True):
                r = ctx.results.get(key(half_turn_spec(m, f, resistance)))
                if r:
                    found[(m, f, resistance)] = r.M_min
    ctx.found.half_turn = found
    if ctx.reduced:
        ctx.found.half_turn_pair = pair(ctx, found[(11.0, 0.4, True)])
    s = ctx.screen
    bound = " and ".join(f"{RIGID_BASE * m * s['g'] * s['e']:.2f}" for m in paper.UNBALANCES)
    L = ["## First half-turn (Table 3)", ""]
    L.append(
        "A constant moment in the drive's sense from the rest state; success when phi + beta reaches −3π/2 within "
        "10 s; a trial stops when omega reverses (or the constant resistance holds the rotor). Bisection to "
        "0.01 N·m; the value given is the smallest moment found to succeed. The rigid-base bound of docs/model.md "
        f"without resistance is {RIGID_BASE}·m_n·g·e: {bound} N·m."
    )
    L.append("")
    heads = [
        f"{m:.0f} kg paper | {m:.0f} kg, M_r = 0 | {m:.0f} kg, M_r = {paper.M_R_INCREASED[m]:g} | diff"
        for m in paper.UNBALANCES
    ]
    L.append("| feed | " + " | ".join(heads) + " |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for f in paper.FEEDS:
        cells = []
        for m in paper.UNBALANCES:
            p = paper.value(m, f, "M_half_turn")
            h0, h1 = found.get((m, f, False)), found.get((m, f, True))
            cells += [f"{p:.2f}", fmt(h0, 4), fmt(h1, 4), pct(rel(h1, p), 2) if h1 is not None else "–"]
        L.append(f"| {100 * f:.0f} % | " + " | ".join(cells) + " |")
    if ctx.found.half_turn_pair:
        L.append("")
        L.append(ctx.found.half_turn_pair["text"] + ".")
    L.append("")
    return L
