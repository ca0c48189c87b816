"""Convergence in the feed layout: the steady A_x, A_y and v_transport_mean and the start-up
maxima of Table 1 (x, y, alpha, as the reproduction reads them at the switch-off) at 11 kg and
20 % feed for C = 1, 2, 4, 8, 16 columns (L = 4 layers) and L = 1, 2, 4, 8 layers (C = 4), each
the mean over the reproduction's ensemble of perturbed starts (`maxima_cases.member`), with its
change from the next coarser layout. The Kloss drive from rest, supply off at 15 s, as the
reproduction's transients (`reproduction.cosim`); the run stops at the switch-off, where every
figure here is read. A layout's contacts have k0, k1 times 4/C, their share of the paper's
contact area (docs/model.md, "Layouts"), so that the bed is as stiff in every layout: a second
run of the columns scales k0 and k1 by C/4, each contact as stiff as the 4 × 4's whatever its
area, to show what that scaling does. Prints the Markdown tables of
docs/model.md, "Convergence in the layout".
Needs each layout's FMU (`scripts/build-fmus --layout CxL` in a checkout writes
target/fmu/SuspendedScreen_CxL.fmu; 4 × 4 is the default FMU), from the folder `--fmus` names
or where the package finds its FMUs (`paths.fmu_path`).

    screen-fmu layout-convergence [--members 5] [--fmus DIR]
"""

import statistics
from dataclasses import replace
from pathlib import Path

from screen_fmu.command_line import parser
from screen_fmu.errors import ScreenFmuError
from screen_fmu.paths import FMU_DIR, fmu_path
from screen_fmu.reproduction.cosim import case_of, cosimulate
from screen_fmu.reproduction.maxima_cases import ENSEMBLE, T_OFF, spec
from screen_fmu.slave import start_values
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


def layout_path(columns, layers, folder=FMU_DIR):
    """The screen FMU of a layout in `folder`: the default one (wherever the package finds it) for 4 × 4."""
    if (columns, layers) == (4, 4):
        return fmu_path()
    return folder / f"SuspendedScreen_{columns}x{layers}.fmu"


def at_switch_off(screen_fmu, case):
    """The reproduction's transient `case` (a spec) on the screen FMU `screen_fmu` run from rest
    to its switch-off: the figures of `summary.Summary` read there (steady over the 2 s before
    it, start-up maxima), as the reproduction reads a transient's."""
    motor_fmu = fmu_path("InductionMotor")
    defaults = (start_values(screen_fmu), start_values(motor_fmu))
    run = replace(case_of(case, defaults, T_OFF, T_OFF), fmu=screen_fmu, motor_fmu=motor_fmu)
    return Summary.of(cosimulate(run), T_OFF, run.screen_parameters()).flat()


def check_built(layouts, folder):
    """A ScreenFmuError naming the layouts whose FMU is missing and the command that builds them."""
    absent = [f"{c}x{n}" for c, n in layouts if not layout_path(c, n, folder).exists()]
    if absent:
        raise ScreenFmuError(
            f"no SuspendedScreen_{{{','.join(absent)}}}.fmu in {folder}: build them in a checkout with "
            "scripts/build-fmus " + " ".join(f"--layout {a}" for a in absent)
        )


def ensemble_means(fmu, members, m_n=M_N, feed=FEED, move=None):
    """Mean and standard deviation of each of FIGURES over the ensemble `members`."""
    runs = [at_switch_off(fmu, spec(m_n, feed, i, move)) for i in members]
    return {q: (statistics.fmean(r[q] for r in runs), statistics.pstdev(r[q] for r in runs)) for q, _, _ in FIGURES}


def per_contact(columns):
    """The move that gives each contact the 4 × 4's stiffness, undoing the layout's area scaling."""
    return {"scale": {"k0": columns / 4, "k1": columns / 4}}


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


def main(argv=None, prog=None):
    p = parser(prog, __doc__)
    p.add_argument("--members", type=int, default=len(ENSEMBLE), help="ensemble members per layout (0, 1, …)")
    p.add_argument("--fmus", type=Path, default=FMU_DIR, help=f"folder of the layouts' FMUs (default: {FMU_DIR})")
    args = p.parse_args(argv)
    check_built(COLUMNS + LAYERS, args.fmus)
    members = range(args.members)
    rows = [
        [((c, n), ensemble_means(layout_path(c, n, args.fmus), members)) for c, n in group]
        for group in (COLUMNS, LAYERS)
    ]
    print("The FMUs' defaults (each contact 4/C of k0, k1):\n")
    print("\n".join(table(rows)))
    rows = [[((c, n), ensemble_means(layout_path(c, n, args.fmus), members, move=per_contact(c))) for c, n in COLUMNS]]
    print("\nk0, k1 scaled by C/4 (each contact as stiff as the 4 × 4's):\n")
    print("\n".join(table(rows)))
