"""Work-precision study: body error against a converged reference, and cost, for the event
integrator at several tolerances and RK4 at several steps, light and heavy feed.

    screen-fmu work-precision [--out DIR]

It runs the native runner screen-run of crates/screen-studies with cargo, so it needs a checkout
with the Rust toolchain; prints its table and writes DIR/work-precision.png (DIR: ./out unless
given; `--out docs/figures` in a checkout replaces the figure of docs/performance.md).
"""

import csv
import io
import subprocess

from screen_fmu import plotting
from screen_fmu.command_line import checkout_with_cargo, out_option, parser


def main(argv=None, prog=None):
    p = parser(prog, __doc__)
    out_option(p, "work-precision.png")
    args = p.parse_args(argv)
    root = checkout_with_cargo(prog)
    command = ["cargo", "run", "--release", "-p", "screen-studies", "--bin", "screen-run", "--", "work-precision"]
    out = subprocess.run(command, cwd=root, check=True, stdout=subprocess.PIPE, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    print(out)
    fig, axes = plotting.pyplot().subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, feed in zip(axes, ["0.001", "0.4"]):
        for method, step, marker in [("events", "0.001", "o"), ("events", "0.01", "^"), ("rk4", "0.001", "s")]:
            sel = [r for r in rows if r["feed"] == feed and r["method"] == method and r["step_s"] == step]
            cost = [float(r["rhs_per_second"]) for r in sel]
            error = [max(float(r["max_body_error_m"]), 1e-13) for r in sel]
            ax.loglog(cost, error, marker=marker, label=f"{method}, {1e3 * float(step):g}-ms steps")
            for r, c, e in zip(sel, cost, error):
                ax.annotate(r["setting"].split()[-1], (c, e), fontsize=7, xytext=(3, 3), textcoords="offset points")
        ax.set_title(f"feed {feed}: 0.2 s after 8 s of start-up")
        ax.set_xlabel("right-hand sides per simulated second")
        ax.grid(alpha=0.3, which="both")
        ax.legend()
    axes[0].set_ylabel("largest body error against the reference [m]")
    args.out.mkdir(parents=True, exist_ok=True)
    plotting.save(fig, args.out / "work-precision.png")
