"""Sensitivity to the parameters the paper does not give: each moved alone both ways (the drive
sense reversed), its headline numbers against those with the defaults."""

import math

import numpy as np

from screen_fmu import paper
from screen_fmu.reproduction.numbers import fmt, pct, rel
from screen_fmu.reproduction.plan import SENS_T_OFFS, half_turn_spec, key, steady_spec, transient_spec

HEAD_STEADY = [(11.0, 0.001), (11.0, 0.3), (20.0, 0.001), (20.0, 0.3)]
HEAD_COAST = [(11.0, 0.001), (11.0, 0.4), (20.0, 0.001), (20.0, 0.4)]


def perturbations(ctx):
    """(label, mod) of each run: the parameters docs/model.md had to choose, from the
    FMUs' start values (mod: the spec's changes)."""
    c, m_k, s_k = ctx.screen["c"], ctx.motor["M_k"], ctx.motor["s_k"]
    return [
        ("beta = 13°", {"params": {"beta": math.radians(13.0)}}),
        ("beta = 17°", {"params": {"beta": math.radians(17.0)}}),
        ("psi = 0.05", {"params": {"psi": 0.05}}),
        ("psi = 0.15", {"params": {"psi": 0.15}}),
        ("c × 0.7", {"params": {"c": 0.7 * c}}),
        ("c × 1.3", {"params": {"c": 1.3 * c}}),
        ("J_rotor × 0.8", {"scale": {"J_rotor": 0.8}}),
        ("J_rotor × 1.2", {"scale": {"J_rotor": 1.2}}),
        ("M_k × 0.8", {"drive": {"M_k": 0.8 * m_k}}),
        ("M_k × 1.2", {"drive": {"M_k": 1.2 * m_k}}),
        ("s_k × 0.8", {"drive": {"s_k": 0.8 * s_k}}),
        ("s_k × 1.2", {"drive": {"s_k": 1.2 * s_k}}),
        ("positive drive sense", {"drive": {"sense": -ctx.motor["sense"]}}),
    ]


def headline_specs(mod):
    specs = [steady_spec(m, f, stop=12.0, mod=mod) for m, f in HEAD_STEADY]
    specs += [transient_spec(m, f, t, mod=mod) for m, f in HEAD_COAST for t in SENS_T_OFFS]
    if "drive" not in mod or "sense" in mod.get("drive", {}):  # M_k, s_k do not enter a constant moment
        specs.append(half_turn_spec(11.0, 0.001, False, mod=mod))
    return specs


def headline(results, mod):
    """The headline numbers of one parameter set (None where not run)."""
    out = {}
    for m, f in HEAD_STEADY:
        r = results.get(key(steady_spec(m, f, stop=12.0, mod=mod)))
        tag = f"{m:.0f}/{f:g}"
        out[f"A_x {tag}"] = r and r.A_x
        out[f"A_y {tag}"] = r and r.A_y
        if f > 0.01:
            out[f"v {tag}"] = r and r.v_transport
    for m, f in HEAD_COAST:
        rs = [results.get(key(transient_spec(m, f, t, mod=mod))) for t in SENS_T_OFFS]
        out[f"T {m:.0f}/{f:g}"] = float(np.mean([r.coasting_time for r in rs])) if all(rs) else None
    r = results.get(key(half_turn_spec(11.0, 0.001, False, mod=mod)))
    out["M½ 11/0.001"] = r and r.M_min
    return out


def paper_headline():
    out = {}
    for m, f in HEAD_STEADY:
        ax, ay, v = (paper.value(m, f, q) for q in ("A_x", "A_y", "v"))
        tag = f"{m:.0f}/{f:g}"
        out[f"A_x {tag}"], out[f"A_y {tag}"] = ax, ay
        if v is not None:
            out[f"v {tag}"] = v
    for m, f in HEAD_COAST:
        out[f"T {m:.0f}/{f:g}"] = paper.value(m, f, "t_coast")
    return out


def plan(ctx):
    if ctx.reduced:
        return []
    return headline_specs({}) + [s for _, mod in perturbations(ctx) for s in headline_specs(mod)]


def section(ctx):
    """The table; records (headline with the defaults, [(label, mod, headline)]) in
    ctx.found.sensitivity for the calibration."""
    if ctx.reduced:
        return []
    base = headline(ctx.results, {})
    rows = [(label, mod, headline(ctx.results, mod)) for label, mod in perturbations(ctx)]
    ctx.found.sensitivity = (base, rows)
    cols = list(base)
    L = ["## Sensitivity to the parameters the paper does not give", ""]
    L.append(
        "Headline numbers (steady over 10–12 s; coasting time T as the mean over switch-off at "
        f"{' and '.join(f'{t:g}' for t in SENS_T_OFFS)} s; M½ the half-turn moment without resistance), "
        "model with the defaults, then the relative change for each parameter moved alone. "
        "Tags are m_n/feed. The drive constants do not enter the half-turn (a constant moment)."
    )
    L.append("")
    L.append("| parameter | " + " | ".join(cols) + " |")
    L.append("|---|" + "---|" * len(cols))
    ref = paper_headline()
    L.append("| paper | " + " | ".join(fmt(ref.get(k), 3) if k in ref else "–" for k in cols) + " |")
    L.append("| defaults | " + " | ".join(fmt(base[k], 4) for k in cols) + " |")
    for label, _, head in rows:
        L.append(
            f"| {label} | "
            + " | ".join(pct(rel(head[k], base[k]), 1) if head.get(k) is not None and base[k] else "–" for k in cols)
            + " |"
        )
    L.append("")
    return L
