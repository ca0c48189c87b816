"""What sets the start-up maxima: the start-up and coasting maxima of x, y, alpha (Tables 1–2)
at four cases when one parameter moves alone over a stated range, each maximum's own scatter
from a small ensemble of perturbed starts, and which parameters make alpha's start-up maximum
grow with the feed (`maxima_findings`), and the feed profile's study (data/feed_profile.csv,
`studies.feed_profile`)."""

from screen_fmu.reproduction import maxima_findings, maxima_tables
from screen_fmu.reproduction.maxima_cases import FULL, MU_STEP, QUANTITIES, REDUCED, T_OFF, spec, spread, stats
from screen_fmu.studies import feed_profile


def layout(ctx):
    return REDUCED if ctx.reduced else FULL


def plan(ctx):
    """Every transient the section needs."""
    lay = layout(ctx)
    specs = [spec(m, f, i) for m, f in lay["cases"] for i in lay["ensemble"]]
    for _, _, ends in lay["moves"]:
        specs += [spec(m, f, i, move) for move in ends for m, f in lay["cases"] for i in lay["moved"]]
    return specs


def analyse(ctx):
    """The defaults' ensemble by case, each move's relative change of each quantity and the
    spread of its perturbed members (their range over the defaults' mean; None with one member)."""
    lay = layout(ctx)
    base = {(m, f): stats(ctx.results, m, f, lay["ensemble"]) for m, f in lay["cases"]}
    changes, spreads = [], []
    for name, span, ends in lay["moves"]:
        rel, apart = [], []
        for move in ends:
            row, row_apart = {}, {}
            for m, f in lay["cases"]:
                moved, mean = stats(ctx.results, m, f, lay["moved"], move), base[(m, f)]
                row[(m, f)] = {q: moved[q][0] / mean[q][0] - 1.0 for q in QUANTITIES}
                ranges = spread(ctx.results, m, f, lay["moved"], move)
                row_apart[(m, f)] = {q: ranges[q] / mean[q][0] if len(lay["moved"]) > 1 else None for q in QUANTITIES}
            rel.append(row)
            apart.append(row_apart)
        changes.append((name, span, rel))
        spreads.append(apart)
    return {"base": base, "changes": changes, "spreads": spreads, "cases": lay["cases"], "moved": lay["moved"]}


def section(ctx):
    """The section's lines; records its analysis in ctx.found.maxima."""
    a = ctx.found.maxima = analyse(ctx)
    lay = layout(ctx)
    L = ["## What sets the start-up maxima", ""]
    L.append(
        f"The cases {', '.join(f'{m:.0f} kg / {100 * f:.0f} %' for m, f in a['cases'])} run as the transients "
        f"above (Kloss drive, supply off at {T_OFF:g} s), each with "
        "one parameter moved alone to either end of a range a designer would consider. The scatter of each maximum "
        "itself comes from a small ensemble of perturbed starts: member i switches on at `t_on` = i ms with `mu` "
        f"larger by i·{MU_STEP:g} of itself, members "
        + ", ".join(map(str, lay["ensemble"]))
        + " for the defaults, "
        + ", ".join(map(str, lay["moved"]))
        + " for each move (their mean); timed in the header."
    )
    return L + [""] + maxima_findings.findings(a) + maxima_tables.tables(a) + feed_profile.lines() + [""]
