"""The transient resonance (the paper's Tables 1 and 2): start-up from rest, supply off,
coasting to the first reversal of omega, over an ensemble of switch-off times (the slow end of
coasting is chaotic)."""

import numpy as np

from screen_fmu import paper
from screen_fmu.reproduction.numbers import pct, rel
from screen_fmu.reproduction.plan import SPEED_FEEDS, T_OFF, T_OFFS, key, transient_spec

QUANTITIES = (
    "x_start_up",
    "y_start_up",
    "alpha_start_up",
    "x_coasting",
    "y_coasting",
    "alpha_coasting",
    "coasting_time",
)


def t_offs(ctx):
    return [T_OFF] if ctx.reduced else T_OFFS


def spec(ctx, m_n, feed, t_off):
    return transient_spec(m_n, feed, t_off, trace=(not ctx.reduced and t_off == T_OFF and feed in SPEED_FEEDS))


def plan(ctx):
    if ctx.reduced:
        return [spec(ctx, 11.0, 0.4, T_OFF)]
    return [spec(ctx, m, f, t) for m in paper.UNBALANCES for f in paper.FEEDS for t in t_offs(ctx)]


def ensemble(ctx, m, f):
    """Mean, standard deviation, range and size of each quantity over the switch-off times run,
    and the trace of the one that has it (None where none ran)."""
    rs = [ctx.results.get(key(spec(ctx, m, f, t))) for t in t_offs(ctx)]
    rs = [r for r in rs if r]
    if not rs:
        return None
    out = {}
    for q in QUANTITIES:
        v = np.array([getattr(r, q) for r in rs])
        out[q] = {
            "mean": float(v.mean()),
            "std": float(v.std(ddof=1)) if len(v) > 1 else 0.0,
            "min": float(v.min()),
            "max": float(v.max()),
            "n": len(v),
        }
    out["trace"] = next((r.trace for r in rs if r.trace is not None), None)
    return out


def section(ctx):
    """Tables 1 and 2 against the paper's; records the ensembles in ctx.found.transient."""
    found = {(m, f): e for m in paper.UNBALANCES for f in paper.FEEDS if (e := ensemble(ctx, m, f))}
    ctx.found.transient = found
    L = ["## Transient resonance (Tables 1 and 2)", ""]
    n_ens = max((t["coasting_time"]["n"] for t in found.values()), default=0)
    L.append(
        f"Start-up from rest, supply off, coasting to the first reversal of omega. docs/model.md: the slow end of "
        f"coasting is chaotic, so every transient case runs over an ensemble of {n_ens} switch-off times "
        f"({', '.join(f'{t:g}' for t in (T_OFFS if n_ens > 1 else [T_OFF]))} s); the table gives the ensemble "
        "mean, its standard deviation (±) and the difference of the mean from the paper. Start-up maxima do not "
        "depend on the switch-off time (± 0)."
    )
    L.append("")
    for m in paper.UNBALANCES:
        rows = [(f, found[(m, f)]) for f in paper.FEEDS if (m, f) in found]
        if rows:
            L += table(m, rows)
    return L


def table(m, rows):
    L = [f"### Table {1 if m < 15 else 2}: m_n = {m:.0f} kg (throw {paper.THROW[m]})", ""]
    L.append(
        "| feed | phase | x_max paper | x_max model | diff | y_max paper | y_max model | diff | alpha_max paper | "
        "alpha_max model | diff | coasting time paper | model | diff |"
    )
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for f, t in rows:
        for phase, tag, column in (("start-up", "start_up", "start"), ("coasting", "coasting", "coast")):
            cells = []
            for q in ("x", "y", "alpha"):
                e, ref = t[f"{q}_{tag}"], paper.value(m, f, f"{q}_{column}")
                sd = e["std"] if e["std"] > 1e-9 * e["mean"] else 0.0
                cells += [f"{ref:.4g}", f"{e['mean']:.4g} ± {sd:.2g}", pct(rel(e["mean"], ref))]
            if phase == "coasting":
                e, ref = t["coasting_time"], paper.value(m, f, "t_coast")
                cells += [
                    f"{ref:g}",
                    f"{e['mean']:.1f} ± {e['std']:.1f} ({e['min']:.1f}–{e['max']:.1f})",
                    pct(rel(e["mean"], ref)),
                ]
            else:
                cells += ["–", "–", "–"]
            L.append(f"| {100 * f:.0f} % | {phase} | " + " | ".join(cells) + " |")
    L.append("")
    return L
