"""The main job: the screen FMU driven through start-up, steady state, switch-off and
coasting to standstill, with a CSV, a plot and a summary.

    python scripts/main.py [--feed 0.2] [--unbalance 11] [--t-off 15] [--stop 120] [--step 1e-3]
"""

import argparse
import csv
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import master  # noqa: E402
import measure  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--feed", type=float, default=0.2, help="feed mass / m_o")
    p.add_argument("--unbalance", type=float, default=11.0, help="m_n in kg: 11 or 20")
    p.add_argument("--t-off", type=float, default=15.0, help="supply off, s")
    p.add_argument("--stop", type=float, default=120.0, help="latest stop time, s")
    p.add_argument("--step", type=float, default=1e-3, help="communication step, s")
    p.add_argument("--out", type=Path, default=ROOT / "out", help="folder for the CSV and the PNG")
    return p.parse_args(argv)


def start_values(args):
    start = {"feed_ratio": args.feed, "m_n": args.unbalance}
    if args.unbalance > 15:
        start["J_cn"] = 0.15
    return start


def progress_bar(stop):
    last = [0.0]

    def show(t):
        if t - last[0] >= 1.0 or t >= stop:
            last[0] = t
            print(f"\r  simulated {t:6.1f} s", end="", file=sys.stderr, flush=True)

    return show


def main(argv=None):
    args = parse(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    fmu = ROOT / "target" / "fmu" / "SuspendedScreen.fmu"
    screen = master.Slave(str(fmu), "screen", start_values(args))
    drive = master.kloss(t_off=args.t_off)
    clock = time.perf_counter()
    record = master.run(
        screen, drive, args.stop, args.step, stop_when_reversed_after=args.t_off, every=1, progress=progress_bar(args.stop)
    )
    screen.close()
    wall = time.perf_counter() - clock
    print(file=sys.stderr)

    csv_path = args.out / "main.csv"
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(record.names)
        w.writerows(record.rows)

    t = record.column("t")
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(10, 9))
    for ax, (name, label) in zip(axes, [("omega", "omega [rad/s]"), ("x", "x [m]"), ("y", "y [m]"), ("alpha", "alpha [rad]")]):
        ax.plot(t, record.column(name), lw=0.6)
        ax.set_ylabel(label)
        ax.axvline(args.t_off, color="k", ls="--", lw=0.8)
        ax.grid(alpha=0.3)
    axes[0].set_title(f"m_n = {args.unbalance} kg, feed {args.feed}: start-up | steady | supply off at {args.t_off} s, coasting")
    axes[-1].set_xlabel("t [s]")
    png_path = args.out / "main.png"
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)

    steady_part = master.Record(record.names, [r for r in record.rows if r[0] <= args.t_off])
    s = measure.steady(steady_part, 2.0)
    tr = measure.transient(record, args.t_off)
    moment = record.column("M")
    print(f"wrote {csv_path} and {png_path}")
    print(f"simulated {t[-1]:.2f} s in {wall:.1f} s wall")
    print("steady ({} s to {} s): A_x = {A_x:.5f} m  A_y = {A_y:.5f} m  omega = {omega:.2f} rad/s  k_p = {k_p:.2f}  "
          "v_transport = {v_transport:.3f} m/s".format(args.t_off - 2, args.t_off, **s))
    print("start-up maxima: x = {x_start_up:.5f} m  y = {y_start_up:.5f} m  alpha = {alpha_start_up:.5f} rad".format(**tr))
    print("coasting maxima: x = {x_coasting:.5f} m  y = {y_coasting:.5f} m  alpha = {alpha_coasting:.5f} rad".format(**tr))
    print(f"coasting time: {tr['coasting_time']:.2f} s")
    print(f"peak drive moment: {abs(moment).max():.1f} N.m")


if __name__ == "__main__":
    main()
