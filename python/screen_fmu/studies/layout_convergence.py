"""Convergence in the feed layout: the steady A_x, A_y and v_transport_mean and the start-up
maxima of Table 1 (x, y, alpha, as the reproduction reads them at the switch-off) at 11 kg and
20 % feed for C = 1, 2, 4, 8, 16 columns (L = 4 layers) and L = 1, 2, 4, 8 layers (C = 4), each
the mean over the reproduction's ensemble of perturbed starts (`maxima_cases.member`), with its
change from the next coarser layout. The Kloss drive from rest, supply off at 15 s, as the
reproduction's transients (`reproduction.cosim`); the run stops at the switch-off, where every
figure here is read. The contact stiffnesses k0, k1 are per column (one contact each), so C
columns make a bed C/4 times as stiff as the 4 × 4's: a second run of the columns scales k0 and
k1 by 4/C, the stiffness per length of riddle of the 4 × 4. Prints the Markdown tables of
docs/model.md, "Convergence in the layout".
Needs each layout's FMU (`scripts/build-fmus --layout CxL`; 4 × 4 is the default FMU).

    python -m screen_fmu.studies.layout_convergence [--members 5]
"""

import argparse
import statistics

from screen_fmu.paths import FMU_DIR, MOTOR_FMU, SCREEN_FMU
from screen_fmu.reproduction.cosim import cosimulate, screen_parameters
from screen_fmu.reproduction.maxima_cases import ENSEMBLE, T_OFF, spec
from screen_fmu.summary import Summary

M_N, FEED = 11.0, 0.2
COLUMNS = [(c, 4) for c in (1, 2, 4, 8, 16)]  # (C, L)
LAYERS = [(4, n) for n in (1, 2, 4, 8)]
# the figures: name in Summary.flat(), heading, factor to the table's unit
FIGURES = [
    ("A_x", "A_x, mm", 1e3),
    ("A_y", "A_y, mm", 1e3),
    ("v_transport", "v_transport_mean, m/s", 1.0),
    ("x_start_up", "x_max start-up, mm", 1e3),
    ("y_start_up", "y_max start-up, mm", 1e3),
    ("alpha_start_up", "alpha_max start-up, mrad", 1e3),
]


def layout_path(columns, layers):
    """The screen FMU of a layout: the default one for 4 × 4."""
    if (columns, layers) == (4, 4):
        return SCREEN_FMU
    return FMU_DIR / f"SuspendedScreen_{columns}x{layers}.fmu"


def at_switch_off(fmus, case):
    """The reproduction's transient `case` (a spec) run from rest to its switch-off: the figures
    of `summary.Summary` read there (steady over the 2 s before it, start-up maxima)."""
    fmus = tuple(str(f) for f in fmus)
    record = cosimulate(fmus, case, T_OFF, T_OFF)
    return Summary.of(record, T_OFF, screen_parameters(case, fmus[0])).flat()


def missing(layouts):
    return [layout_path(c, n) for c, n in layouts if not layout_path(c, n).exists()]


def ensemble_means(fmu, members, m_n=M_N, feed=FEED, move=None):
    """Mean and standard deviation of every figure over the ensemble `members`."""
    runs = [at_switch_off((fmu, MOTOR_FMU), spec(m_n, feed, i, move)) for i in members]
    return {q: (statistics.fmean(r[q] for r in runs), statistics.pstdev(r[q] for r in runs)) for q in runs[0]}


def per_length(columns):
    """The move that keeps the bed's stiffness per length of riddle at the 4 × 4's."""
    return {"scale": {"k0": 4 / columns, "k1": 4 / columns}}


def table(rows):
    """The Markdown table: a row per layout, each figure's mean (± its ensemble's standard
    deviation) and its change from the row above within each refinement."""
    head = "| layout C × L | " + " | ".join(f"{h} | change" for _, h, _ in FIGURES) + " |"
    lines = [head, "|---|" + "---|---|" * len(FIGURES)]
    for group in rows:
        before = None
        for (c, n), means in group:
            cells = []
            for q, _, unit in FIGURES:
                mean, sd = means[q]
                change = "–" if before is None else f"{100 * (mean / before[q][0] - 1):+.2f} %"
                cells += [f"{unit * mean:.4g} ± {unit * sd:.2g}", change]
            lines.append(f"| {c} × {n} | " + " | ".join(cells) + " |")
            before = means
    return lines


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--members", type=int, default=len(ENSEMBLE), help="ensemble members per layout (0, 1, …)")
    args = p.parse_args(argv)
    absent = missing(COLUMNS + LAYERS)
    if absent:
        names = " ".join(f"--layout {f.stem.split('_')[1]}" for f in absent)
        raise SystemExit(f"missing {', '.join(map(str, absent))}: run scripts/build-fmus {names}")
    members = range(args.members)
    rows = [[((c, n), ensemble_means(layout_path(c, n), members)) for c, n in group] for group in (COLUMNS, LAYERS)]
    print("The FMUs' defaults (k0, k1 per column):\n")
    print("\n".join(table(rows)))
    rows = [[((c, n), ensemble_means(layout_path(c, n), members, move=per_length(c))) for c, n in COLUMNS]]
    print("\nk0, k1 scaled by 4/C (the 4 × 4's stiffness per length of riddle):\n")
    print("\n".join(table(rows)))


if __name__ == "__main__":
    main()
