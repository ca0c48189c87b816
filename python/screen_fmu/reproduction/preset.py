"""The preset paper_fit (data/presets.csv, written by `screen-fmu fit-preset`): its tables of
Tables 1–2 and the steady amplitudes against the paper beside the defaults', and how many
maxima each brings within 25 % of the paper. The cases are the transients of the section "What
sets the start-up maxima" over every case of Tables 1–2, with and without the preset."""

from screen_fmu import paper, presets
from screen_fmu.reproduction.maxima_cases import MAXIMA, QUANTITIES, STEADY, spec, stats, unit

PRESET = "paper_fit"
CASES = [(m, f) for m in paper.UNBALANCES for f in paper.FEEDS]
TARGETS = QUANTITIES + STEADY
ENSEMBLE = (0, 1, 2)  # the ensemble members (maxima_cases.member) of the tables
WITHIN, STEADY_WITHIN = 0.25, 0.07
TARGET = 45  # maxima within WITHIN
REDUCED = {"cases": [(11.0, 0.4)], "ensemble": (0,)}
FULL = {"cases": CASES, "ensemble": ENSEMBLE}


def mod_of(name=PRESET):
    """The spec modification of a preset: its screen parameters and its drive constants."""
    return presets.mod_of(name)


def paper_targets(m, f):
    return {q: paper.value(m, f, q) for q in TARGETS}


def layout(ctx):
    return REDUCED if ctx.reduced else FULL


def plan(ctx):
    lay = layout(ctx)
    return [spec(m, f, i, mod) for mod in ({}, mod_of()) for m, f in lay["cases"] for i in lay["ensemble"]]


def means(results, mod, cases, members):
    """Ensemble mean and standard deviation of every target by case."""
    return {(m, f): stats(results, m, f, members, mod, TARGETS) for m, f in cases}


def count_within(model, quantities=MAXIMA, within=WITHIN):
    """How many of the quantities lie within `within` of the paper, and of how many."""
    rel = [model[c][q][0] / paper_targets(*c)[q] - 1.0 for c in model for q in quantities]
    return sum(abs(r) <= within for r in rel), len(rel)


def outside(model, within=WITHIN):
    """The maxima more than `within` off the paper, by quantity: the cases and deviations."""
    out = {}
    for c in model:
        for q in MAXIMA:
            dev = model[c][q][0] / paper_targets(*c)[q] - 1.0
            if abs(dev) > within:
                out.setdefault(q, []).append(f"{c[0]:.0f}/{100 * c[1]:.0f} % {100 * dev:+.0f} %")
    return out


def table(models, heads):
    """A Markdown table: each case's paper value and, per label, model value and deviation."""
    labels = list(models)
    L = ["| case | quantity | paper | " + " | ".join(labels) + " |", "|---" * (3 + len(labels)) + "|"]
    for c in next(iter(models.values())):
        for q in heads:
            ref, scale = paper_targets(*c)[q], unit(q)
            cells = [
                f"{scale * models[label][c][q][0]:.3g} ({100 * (models[label][c][q][0] / ref - 1):+.0f} %)"
                for label in labels
            ]
            L.append(f"| {c[0]:.0f} kg / {100 * c[1]:.0f} % | {q} | {scale * ref:.3g} | " + " | ".join(cells) + " |")
    return L


def section(ctx):
    """The preset's values and its tables beside the defaults'; records the counts in ctx.found.preset."""
    lay, mod = layout(ctx), mod_of()
    models = {
        label: means(ctx.results, m, lay["cases"], lay["ensemble"]) for label, m in (("defaults", {}), (PRESET, mod))
    }
    ctx.found.preset = {label: count_within(model) for label, model in models.items()}
    L = ["## The preset paper_fit", ""]
    L.append(
        "A least-squares fit (`screen-fmu fit-preset --presets data/presets.csv`, which rewrites data/presets.csv; "
        "this report only runs the preset's cases) of "
        + ", ".join(f"`{n}`" for part in mod.values() for n in part)
        + " to the 60 maxima of Tables 1–2, the coasting times and the steady amplitudes, each residual "
        "`ln(model/paper)` over the largest of its scatter (the ensemble members "
        + ", ".join(map(str, ENSEMBLE))
        + " of the section above), the paper's two digits and half the target's "
        "tolerance (25 %, 7 % for the steady amplitudes), under a soft-L1 loss. Values (data/presets.csv, the "
        "screen FMU's `preset` = 1):"
    )
    L += ["", "| parameter | default | paper_fit |", "|---|---|---|"]
    for part, defaults in (("params", ctx.screen), ("drive", ctx.motor)):
        L += [f"| {n} | {defaults[n]:g} | {v:.4g} |" for n, v in mod[part].items()]
    L.append("")
    for label, model in models.items():
        n, total = count_within(model)
        ns, ts = count_within(model, MAXIMA[:3])
        steady_n, steady_total = count_within(model, STEADY, STEADY_WITHIN)
        L.append(
            f"- {label}: {n} of {total} maxima within 25 % of the paper ({ns} of {ts} start-up maxima), "
            f"{steady_n} of {steady_total} steady amplitudes within 7 %."
        )
    far = "; ".join(f"{q} ({len(v)}): " + ", ".join(v) for q, v in outside(models[PRESET]).items())
    L += ["", f"Still more than 25 % off with {PRESET}, by maximum (kg / feed, deviation): {far}."]
    if not ctx.reduced and count_within(models[PRESET])[0] < TARGET:
        L[-1] += (
            f" The target of {TARGET} of 60 is not reached: no parameter the paper leaves open moves alpha's "
            "start-up maximum with feed, or x's at 11 kg without feed, near the paper's (the nearest single moves "
            "are in the section above)."
        )
    L += ["", "Tables 1–2 (mm, mrad, s; the ensemble means) and the steady amplitudes (mm), against the paper:", ""]
    return L + table(models, QUANTITIES) + [""] + table(models, STEADY) + [""]
