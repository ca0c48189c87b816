"""The static torque-speed curves of the three drive models in one plot: the Kloss
characteristic of docs/model.md and the equivalent circuits of the single-cage and the double-cage dq
motor, with the data-sheet points of the 4A112MA6 (crates/drives/README.md).

    screen-fmu drive-curves [--out DIR]

It runs the example `curves` of crates/drives with cargo, so it needs a checkout with the Rust
toolchain, and writes DIR/drive-curves.png (DIR: ./out unless given; `--out docs/figures` in a
checkout replaces the figure of docs/drives.md).
"""

import csv
import io
import math
import subprocess

from screen_fmu import plotting
from screen_fmu.command_line import checkout_with_cargo, out_option, parser

# The data sheet: P_n = 3 kW at n_n = 955 rpm, M_start/M_n = 2.0, M_max/M_n = 2.2.
OMEGA_N = 955 * math.pi / 30
M_N = 3000.0 / OMEGA_N


def main(argv=None, prog=None):
    p = parser(prog, __doc__)
    out_option(p, "drive-curves.png")
    args = p.parse_args(argv)
    root = checkout_with_cargo(prog)
    command = ["cargo", "run", "--release", "-q", "-p", "drives", "--example", "curves"]
    out = subprocess.run(command, cwd=root, check=True, stdout=subprocess.PIPE, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    speed = [-float(r["omega"]) for r in rows]
    fig, ax = plotting.pyplot().subplots(figsize=(7, 4.5))
    ax.plot(speed, [-float(r["M_kloss"]) for r in rows], label="Kloss (docs/model.md defaults)")
    ax.plot(speed, [-float(r["M_single"]) for r in rows], label="dq, single cage (equivalent circuit)")
    ax.plot(speed, [-float(r["M_double"]) for r in rows], label="dq, double cage (equivalent circuit, default)")
    ax.plot([0.0, OMEGA_N], [2.0 * M_N, M_N], "ko", label="data sheet: starting and rated moment")
    ax.axhline(2.2 * M_N, color="k", ls=":", lw=1, label="data sheet: breakdown moment")
    ax.set_xlabel("|omega| [rad/s]")
    ax.set_ylabel("|M| [N.m]")
    ax.set_title("Static curves of the drive models, 4A112MA6 (magnitudes, negative sense)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    args.out.mkdir(parents=True, exist_ok=True)
    plotting.save(fig, args.out / "drive-curves.png")
