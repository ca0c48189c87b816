"""A least-squares fit of the parameters that move the maxima (the section "What sets the
start-up maxima") to the paper: the 60 maxima of Tables 1–2, the 10 coasting times and the 20
steady amplitudes, each residual `ln(model / paper)` over its weight: the quantity's own
scatter over an ensemble of perturbed starts, the paper's two digits (half a unit of the
second), or half the target's tolerance (25 % for the maxima and coasting times, 7 % for the
steady amplitudes), the largest; under a soft-L1 loss, so that a residual no parameter closes
does not outweigh the others. The result is the preset `paper_fit` of data/presets.csv.

    .venv/bin/python -m scripts.reproduction.fit [--iterations 4] [--workers 2]

Takes (iterations × (fitted parameters + 1) + 2) × 10 transients, minutes on two workers.
"""

import argparse
import csv
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

from scripts.reproduction import maxima

paper = maxima.paper
ROOT = maxima.ROOT
PRESETS = ROOT / "data" / "presets.csv"
PRESET = "paper_fit"
CASES = [(m, f) for m in paper.UNBALANCES for f in paper.FEEDS]
STEADY = ("A_x", "A_y")
TARGETS = maxima.QUANTITIES + STEADY
ENSEMBLE = (0, 1, 2)  # the members (scripts/reproduction/maxima.py) of the scatter and the tables
WITHIN = 0.25
TARGET = 45  # maxima within WITHIN
STEADY_WITHIN = 0.07
# half the target's tolerance as a floor of the weights, in ln(model/paper)
FLOOR = {q: 0.5 * math.log(1.0 + (STEADY_WITHIN if q in STEADY else WITHIN)) for q in TARGETS}

# The fitted parameters: name, FMU, default, how a step moves it ("log": by a factor e^u, else
# by u·scale), the scale, bounds. d0 sets the lever of the feed about c_o (alpha's start-up
# maximum), J_rotor and c the coasting time and how fast the coasting crosses the modes, psi
# how much they ring, M_k how fast the run-up crosses them.
FITTED = [
    ("d0", "screen", 0.0, "lin", 0.3, (-0.3, 0.3)),
    ("J_rotor", "screen", 0.09, "log", 1.0, (0.045, 0.18)),
    ("c", "screen", 2.3e-4, "log", 1.0, (1e-4, 6e-4)),
    ("psi", "screen", 0.1, "log", 1.0, (0.03, 0.3)),
    ("M_k", "motor", 60.0, "log", 1.0, (36.0, 90.0)),
]


def values(u, fitted=FITTED):
    """Parameter values of the scaled coordinates `u` (0: the defaults), within their bounds."""
    out = {}
    for (name, _, x0, kind, scale, (lo, hi)), ui in zip(fitted, u):
        x = x0 * math.exp(ui * scale) if kind == "log" else x0 + ui * scale
        out[name] = min(max(x, lo), hi)
    return out


def move(vals, fitted=FITTED):
    """The transient spec's move of parameter values by name."""
    where = {name: fmu for name, fmu, *_ in fitted}
    return {"params": {n: v for n, v in vals.items() if where[n] == "screen"},
            "drive": {n: v for n, v in vals.items() if where[n] == "motor"}}


def specs(vals, ensemble=(0,)):
    return [maxima.spec(m, f, t, move(vals)) for m, f in CASES for t in ensemble]


def paper_targets(m, f):
    steady = paper.STEADY[(m, f)]
    out = {q: maxima.paper_value(m, f, q) for q in maxima.QUANTITIES}
    out.update(A_x=steady[0], A_y=steady[1])
    return out


def two_digits(x):
    """Half a unit of a value's second significant digit, relative to it: 2.7 mm → 0.05/2.7."""
    return 0.5 * 10 ** (math.floor(math.log10(abs(x))) - 1) / abs(x)


def means(results, vals, ensemble):
    """Ensemble mean and relative standard deviation of every target by case."""
    out = {}
    for m, f in CASES:
        rs = [results[maxima.key(maxima.spec(m, f, t, move(vals)))] for t in ensemble]
        out[(m, f)] = {q: (float(np.mean([r[q] for r in rs])),
                           float(np.std([r[q] for r in rs]) / abs(np.mean([r[q] for r in rs])))) for q in TARGETS}
    return out


def weights(scatter):
    """Each target's weight: its relative scatter, the paper's two digits or the floor, the largest."""
    return {c: {q: max(scatter[c][q][1], two_digits(paper_targets(*c)[q]), FLOOR[q]) for q in TARGETS}
            for c in CASES}


def residuals(model, sigma):
    """Soft-L1 residuals: z for small z = ln(model/paper)/sigma, growing as sqrt(2|z|) for large."""
    z = np.array([math.log(model[c][q][0] / paper_targets(*c)[q]) / sigma[c][q] for c in CASES for q in TARGETS])
    return np.sign(z) * np.sqrt(2.0 * (np.sqrt(1.0 + z * z) - 1.0))


def count_within(model, quantities=maxima.MAXIMA, within=WITHIN):
    """How many of the quantities lie within `within` of the paper, and of how many."""
    rel = [model[c][q][0] / paper_targets(*c)[q] - 1.0 for c in CASES for q in quantities]
    return sum(abs(r) <= within for r in rel), len(rel)


def fit(workers, iterations, fmus, log=print):
    """Levenberg–Marquardt on the scaled coordinates with a Jacobian of forward differences
    (steps of 0.3: large, since the maxima scatter). Returns the history and the weights."""
    run = lambda ss: maxima.run_all(ss, workers, fmus)  # noqa: E731
    defaults = values(np.zeros(len(FITTED)))
    base = run(specs(defaults, ENSEMBLE))
    scatter = means(base, defaults, ENSEMBLE)
    sigma = weights(scatter)

    def evaluate(points):
        results = run([s for p in points for s in specs(values(p))])
        return [residuals(means(results, values(p), (0,)), sigma) for p in points]

    u = np.zeros(len(FITTED))
    r = residuals(means(base, defaults, (0,)), sigma)
    lam, h = 1.0, 0.3
    history = [{"u": u.tolist(), "values": values(u), "cost": float(r @ r)}]
    log(f"start: cost {r @ r:.1f}")
    for it in range(iterations):
        cols = evaluate([u + h * e for e in np.eye(len(u))])
        jac = np.stack([(c - r) / h for c in cols], axis=1)
        g, a = jac.T @ r, jac.T @ jac
        for _ in range(3):
            step = np.linalg.solve(a + lam * np.diag(np.diag(a) + 1e-9), -g)
            step = np.clip(step, -1.0, 1.0)
            (trial,) = evaluate([u + step])
            if trial @ trial < r @ r:
                u, r, lam = u + step, trial, lam / 3.0
                break
            lam *= 4.0
        history.append({"u": u.tolist(), "values": values(u), "cost": float(r @ r), "lambda": lam})
        log(f"iteration {it + 1}: cost {r @ r:.1f} at {values(u)}")
    return {"history": history, "sigma": {f"{c[0]:g}/{c[1]:g}": s for c, s in sigma.items()},
            "defaults": base, "best": values(u)}


def write_presets(vals, path=PRESETS):
    """data/presets.csv: one row per preset and parameter (the FMU it belongs to named)."""
    where = {name: fmu for name, fmu, *_ in FITTED}
    rows = [row for row in read_presets(path) if row["preset"] != PRESET] if path.exists() else []
    rows += [{"preset": PRESET, "fmu": where[n], "parameter": n, "value": f"{v:.6g}"} for n, v in vals.items()]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["preset", "fmu", "parameter", "value"], lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def read_presets(path=PRESETS):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def preset_values(name=PRESET, path=PRESETS):
    """The parameter values of a preset by name."""
    return {r["parameter"]: float(r["value"]) for r in read_presets(path) if r["preset"] == name}


def outside(model, within=WITHIN):
    """The maxima more than `within` off the paper, by quantity: the cases and deviations."""
    out = {}
    for c in CASES:
        for q in maxima.MAXIMA:
            dev = model[c][q][0] / paper_targets(*c)[q] - 1.0
            if abs(dev) > within:
                out.setdefault(q, []).append(f"{c[0]:.0f}/{100 * c[1]:.0f} % {100 * dev:+.0f} %")
    return out


def table(model_by_label, heads=maxima.QUANTITIES, scale=None):
    """A Markdown table: each case's paper value and, per label, model value and deviation."""
    scale = scale or {q: 1.0 if q == "t_coast" else 1e3 for q in TARGETS}
    labels = list(model_by_label)
    out = ["| case | quantity | paper | " + " | ".join(labels) + " |", "|---" * (3 + len(labels)) + "|"]
    for c in CASES:
        for q in heads:
            ref = paper_targets(*c)[q]
            cells = []
            for label in labels:
                v = model_by_label[label][c][q][0]
                cells.append(f"{scale[q] * v:.3g} ({100 * (v / ref - 1):+.0f} %)")
            out.append(f"| {c[0]:.0f} kg / {100 * c[1]:.0f} % | {q} | {scale[q] * ref:.3g} | " + " | ".join(cells) + " |")
    return out


def section(defaults, preset, vals, timing=None):
    """The Markdown of the preset: its values and its tables beside the defaults'."""
    models = {"defaults": defaults, PRESET: preset}
    out = ["## The preset paper_fit", ""]
    out.append("A least-squares fit (`.venv/bin/python -m scripts.reproduction.fit`"
               + (f", {timing}" if timing else "") + ") of "
               + ", ".join(f"`{n}`" for n, *_ in FITTED)
               + " to the 60 maxima of Tables 1–2, the coasting times and the steady amplitudes, each residual "
               "`ln(model/paper)` over the largest of its scatter (the ensemble members "
               + ", ".join(map(str, ENSEMBLE)) + " of the section above), the paper's two digits and half the "
               "target's tolerance (25 %, 7 % for the steady amplitudes), under a soft-L1 loss. Values "
               "(data/presets.csv, the screen FMU's `preset` = 1):")
    out += ["", "| parameter | default | paper_fit |", "|---|---|---|"]
    for name, _, x0, *_ in FITTED:
        out.append(f"| {name} | {x0:g} | {vals[name]:.4g} |")
    out.append("")
    for label, model in models.items():
        n, total = count_within(model)
        ns, ts = count_within(model, maxima.MAXIMA[:3])
        steady_n, steady_total = count_within(model, STEADY, 0.07)
        out.append(f"- {label}: {n} of {total} maxima within 25 % of the paper ({ns} of {ts} start-up maxima), "
                   f"{steady_n} of {steady_total} steady amplitudes within 7 %.")
    out += ["", f"Still more than 25 % off with {PRESET}, by maximum (kg / feed, deviation): "
            + "; ".join(f"{q} ({len(v)}): " + ", ".join(v) for q, v in outside(preset).items())
            + "."]
    if count_within(preset)[0] < TARGET:
        out[-1] += (f" The target of {TARGET} of 60 is not reached: no parameter the paper leaves open moves alpha's "
                    "start-up maximum with feed, or x's at 11 kg without feed, near the paper's (the nearest single "
                    "moves are in the section above).")
    out += ["", "Tables 1–2 (mm, mrad, s; the ensemble means) and the steady amplitudes (mm), "
            "against the paper:", ""]
    out += table(models)
    out += [""]
    out += table(models, STEADY)
    return "\n".join(out) + "\n"


def final_tables(workers, vals, fmus):
    """The ensemble means of the defaults and of `vals` over every case."""
    defaults = values(np.zeros(len(FITTED)))
    results = maxima.run_all(specs(defaults, ENSEMBLE) + specs(vals, ENSEMBLE), workers, fmus)
    return means(results, defaults, ENSEMBLE), means(results, vals, ENSEMBLE)


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--iterations", type=int, default=4, help="Levenberg–Marquardt iterations")
    p.add_argument("--tables-only", action="store_true", help="the tables of the preset in data/presets.csv")
    p.add_argument("--out", type=Path, default=ROOT / "out" / "fit.json", help="the fit's history")
    p.add_argument("--markdown", type=Path, default=ROOT / "out" / "fit.md", help="the section's Markdown")
    return p.parse_args(argv)


def main(argv=None):
    args = parse(argv)
    clock = time.perf_counter()
    with maxima.private_fmus() as fmus:
        if not args.tables_only:
            result = fit(args.workers, args.iterations, fmus, log=lambda s: print(s, file=sys.stderr, flush=True))
            args.out.parent.mkdir(parents=True, exist_ok=True)
            args.out.write_text(json.dumps({k: v for k, v in result.items() if k != "defaults"}, indent=1))
            write_presets(result["best"])
        vals = preset_values()
        defaults, preset = final_tables(args.workers, vals, fmus)
    timing = f"{time.perf_counter() - clock:.0f} s on {args.workers} worker processes"
    args.markdown.write_text(section(defaults, preset, vals, timing))
    print(f"wrote {args.markdown}: {timing}", file=sys.stderr)


if __name__ == "__main__":
    main()
