"""The steady state (the paper's Figs. 6–15 and its steady table): the ten cases from rest,
measured over 10–12 s, run on to STEADY_STOP for the window-to-window scatter."""

from screen_fmu import paper
from screen_fmu.reproduction.numbers import fmt, pct, rel
from screen_fmu.reproduction.plan import COLUMN_FEEDS, key, steady_spec


def spec(ctx, m_n, feed):
    if ctx.reduced:
        return steady_spec(m_n, feed, stop=12.0)
    return steady_spec(m_n, feed, trace=feed in COLUMN_FEEDS)


def plan(ctx):
    if ctx.reduced:
        return [spec(ctx, 11.0, 0.001), spec(ctx, 11.0, 0.4)]
    return [spec(ctx, m_n, feed) for m_n in paper.UNBALANCES for feed in paper.FEEDS]


def section(ctx):
    """The table against the paper's; records the cases run in ctx.found.steady by (m_n, feed)."""
    found = {
        (m, f): ctx.results[key(spec(ctx, m, f))]
        for m in paper.UNBALANCES
        for f in paper.FEEDS
        if key(spec(ctx, m, f)) in ctx.results
    }
    ctx.found.steady = found
    L = ["## Steady state (the paper's Figs. 6–15)", ""]
    L.append(
        "Kloss drive from rest, measured over 10–12 s. The velocity scatter is the range over the five 2-s "
        "windows ending at 12, 14, …, 20 s of the same run."
    )
    L.append("")
    L.append(
        "| m_n | feed | A_x paper | A_x model | diff | A_y paper | A_y model | diff | k_p | omega [rad/s] | "
        "v paper | v model | v range over windows |"
    )
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (m, f), s in sorted(found.items()):
        ax, ay, v = (paper.value(m, f, q) for q in ("A_x", "A_y", "v"))
        vw = [w.v_transport for w in s.windows]
        L.append(
            f"| {m:.0f} | {f:g} | {ax:.4f} | {s.A_x:.5f} | {pct(rel(s.A_x, ax))} | {ay:.4f} | "
            f"{s.A_y:.5f} | {pct(rel(s.A_y, ay))} | {s.k_p:.2f} | {abs(s.omega):.2f} | "
            f"{fmt(v, 3) if v else '–'} | {s.v_transport:.3f} | {min(vw):.3f} – {max(vw):.3f} |"
        )
    amp = [abs(rel(getattr(s, q), paper.value(*k, q))) for k, s in found.items() for q in ("A_x", "A_y")]
    if amp:
        L.append("")
        L.append(f"Largest amplitude difference: {100 * max(amp):.1f} % (the paper gives two significant digits).")
    L.append("")
    return L


def stroke_kind(s):
    """single-stroke: the sieve load repeats every revolution; double-stroke: every two;
    irregular: neither (differences above half the mean load)."""
    if min(s.d1, s.d2) > 0.5:
        return "irregular"
    return "double-stroke" if s.d2 < 0.7 * s.d1 else "single-stroke"
