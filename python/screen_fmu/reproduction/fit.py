"""A least-squares fit of the parameters that move the maxima (the section "What sets the
start-up maxima") to the paper: the 60 maxima of Tables 1–2, the 10 coasting times and the 20
steady amplitudes, each residual `ln(model / paper)` over its weight: the quantity's own
scatter over an ensemble of perturbed starts, the paper's two digits (half a unit of the
second), or half the target's tolerance (25 % for the maxima and coasting times, 7 % for the
steady amplitudes), the largest; under a soft-L1 loss, so that a residual no parameter closes
does not outweigh the others. The result is the preset `paper_fit` of data/presets.csv
(`preset`); `screen-fmu fit-preset` is its command."""

import csv
import math

import numpy as np

from screen_fmu.presets import PRESETS, read_presets
from screen_fmu.reproduction.maxima_cases import spec
from screen_fmu.reproduction.preset import (
    CASES,
    ENSEMBLE,
    PRESET,
    STEADY,
    STEADY_WITHIN,
    TARGETS,
    WITHIN,
    means,
    paper_targets,
)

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


def values(u):
    """Parameter values of the scaled coordinates `u` (0: the defaults), within their bounds."""
    out = {}
    for (name, _, x0, kind, scale, (lo, hi)), ui in zip(FITTED, u):
        x = x0 * math.exp(ui * scale) if kind == "log" else x0 + ui * scale
        out[name] = float(min(max(x, lo), hi))
    return out


def move(vals):
    """The spec modification of parameter values by name (the preset's form, `preset.mod_of`)."""
    where = {name: fmu for name, fmu, *_ in FITTED}
    return {
        "params": {n: v for n, v in vals.items() if where[n] == "screen"},
        "drive": {n: v for n, v in vals.items() if where[n] == "motor"},
    }


def two_digits(x):
    """Half a unit of a value's second significant digit, relative to it: 2.7 mm → 0.05/2.7."""
    return 0.5 * 10 ** (math.floor(math.log10(abs(x))) - 1) / abs(x)


def weights(scatter):
    """Each target's weight: its relative scatter, the paper's two digits or the floor, the largest."""
    return {
        c: {q: max(sd / abs(mean), two_digits(paper_targets(*c)[q]), FLOOR[q]) for q, (mean, sd) in s.items()}
        for c, s in scatter.items()
    }


def residuals(model, sigma):
    """Soft-L1 residuals: z for small z = ln(model/paper)/sigma, growing as sqrt(2|z|) for large."""
    z = np.array([math.log(model[c][q][0] / paper_targets(*c)[q]) / sigma[c][q] for c in CASES for q in TARGETS])
    return np.sign(z) * np.sqrt(2.0 * (np.sqrt(1.0 + z * z) - 1.0))


def fit(runner, iterations, log=print):
    """Levenberg–Marquardt on the scaled coordinates with a Jacobian of forward differences
    (steps of 0.3: large, since the maxima scatter), the cases on `runner` (cache.Runner).
    Returns the best values and the history."""

    def model(u, members=(0,)):
        mod = move(values(u))
        runner.run([spec(m, f, i, mod) for m, f in CASES for i in members], "fit")
        return means(runner.results, mod, CASES, members)

    sigma = weights(model(np.zeros(len(FITTED)), ENSEMBLE))
    u = np.zeros(len(FITTED))
    r = residuals(model(u), sigma)
    lam, h = 1.0, 0.3
    history = [{"values": values(u), "cost": float(r @ r)}]
    log(f"start: cost {r @ r:.1f}")
    for it in range(iterations):
        jac = np.stack([(residuals(model(u + h * e), sigma) - r) / h for e in np.eye(len(u))], axis=1)
        g, a = jac.T @ r, jac.T @ jac
        for _ in range(3):
            step = np.clip(np.linalg.solve(a + lam * np.diag(np.diag(a) + 1e-9), -g), -1.0, 1.0)
            trial = residuals(model(u + step), sigma)
            if trial @ trial < r @ r:
                u, r, lam = u + step, trial, lam / 3.0
                break
            lam *= 4.0
        history.append({"values": values(u), "cost": float(r @ r), "lambda": lam})
        log(f"iteration {it + 1}: cost {r @ r:.1f} at {values(u)}")
    return values(u), history


def write_presets(vals, path=PRESETS):
    """data/presets.csv: one row per preset and parameter (the FMU it belongs to named)."""
    where = {name: fmu for name, fmu, *_ in FITTED}
    rows = [row for row in read_presets(path) if row["preset"] != PRESET] if path.exists() else []
    rows += [{"preset": PRESET, "fmu": where[n], "parameter": n, "value": f"{v:.6g}"} for n, v in vals.items()]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["preset", "fmu", "parameter", "value"], lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
