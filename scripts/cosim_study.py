"""The effect of the communication step: the two FMUs co-simulated by the fmpy master
(scripts/master.py) with the inputs held (zero-order hold) and extrapolated with the FMUs'
output derivatives, and by libcosim (scripts/libcosim_run.py, which sends no input
derivatives), against the monolithic run with the motor inside the screen's integrator (no
communication step). Every figure is what the FMUs measure themselves (the screen's running
measures, sampled every 0.25 ms from its dense output; the monolithic run's are the same code).
Prints a Markdown table of the steady speed and amplitudes, the start-up and coasting maxima,
the coasting time, the largest deviation and the real-time factor of the fmpy loop.

    python scripts/cosim_study.py [--motor dq|kloss] [--feed 0.2] [--steps-ms 1 2 5 10] [--no-libcosim]
    python scripts/cosim_study.py --sampling [--motor dq|kloss]

--sampling measures instead the monolithic run itself from records sampled every 0.25 to 2 ms
(scripts/measure.py, as a master's record of its communication points is measured) and shows
the per-revolution amplitudes of y in the window, which fall in two groups.
"""

import argparse
import csv
import io
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

import libcosim_run
import main as main_job
import master
import measure

ROOT = Path(__file__).resolve().parent.parent
COLUMNS = [
    ("omega", "{:.3f}"),
    ("A_x", "{:.5f}"),
    ("A_y", "{:.5f}"),
    ("x_start_up", "{:.5f}"),
    ("y_start_up", "{:.5f}"),
    ("alpha_start_up", "{:.5f}"),
    ("x_coasting", "{:.5f}"),
    ("y_coasting", "{:.5f}"),
    ("alpha_coasting", "{:.5f}"),
    ("coasting_time", "{:.2f}"),
]


def monolithic_output(motor, *options):
    """What examples/monolithic.rs (built by cargo) writes with `options`."""
    command = [
        "cargo",
        "run",
        "--release",
        "--quiet",
        "-p",
        "screen-studies",
        "--example",
        "monolithic",
        "--",
        "--drive",
        motor,
        *options,
    ]
    return subprocess.run(command, cwd=ROOT, check=True, capture_output=True, text=True).stdout


def monolithic(motor, feed=0.2, unbalance=11.0, t_off=15.0, stop=None):
    """The monolithic reference's summary figures (the screen's running measures)."""
    options = ["--feed", str(feed), "--unbalance", str(unbalance), "--t-off", str(t_off), "--summary"]
    return json.loads(monolithic_output(motor, *options, *([] if stop is None else ["--stop", str(stop)])))


def sampling(motor, feed, t_off=15.0):
    """The steady amplitudes of the monolithic run measured from records of several sampling
    intervals, and its per-revolution amplitudes of y split at their largest gap."""
    print("| record sampled every | A_x, m | A_y, m | per-revolution A_y: lower group, m (revolutions) | upper group |")
    print("|---|---|---|---|---|")
    for sample in (2.5e-4, 5e-4, 1e-3, 2e-3):
        out = monolithic_output(motor, "--feed", str(feed), "--stop", str(t_off), "--sample", str(sample))
        rows = list(csv.reader(io.StringIO(out)))
        record = master.Record(rows[0], [[float(v) for v in r] for r in rows[1:]])
        s = measure.steady(record, 2.0)
        t = record.column("t")
        sel = t >= t_off - 2.0 - 1e-9
        a = np.sort(measure.amplitudes_per_revolution(t[sel], record.column("phi")[sel], record.column("y")[sel]))
        cut = int(np.argmax(np.diff(a))) + 1
        groups = [f"{g.mean():.6f} ({len(g)})" for g in (a[:cut], a[cut:])]
        print(f"| {sample * 1e3:g} ms | {s['A_x']:.6f} | {s['A_y']:.6f} | {groups[0]} | {groups[1]} |", flush=True)


def case(motor, feed, t_off=15.0, stop=None):
    """The start values of the main job's default case with this motor."""
    args = main_job.parse(["--motor", motor, "--feed", str(feed), "--t-off", str(t_off)])
    c = main_job.scenario(args)
    if stop is not None:
        c["stop"] = stop
    return c


def deviation(m, reference):
    """The largest relative deviation of any figure from the reference's, %."""
    return max(abs(100 * (m[q] / reference[q] - 1)) for q, _ in COLUMNS)


def row(name, m, reference=None, rtf=None):
    cells = [
        fmt.format(m[q]) + ("" if reference is None else f" ({100 * (m[q] / reference[q] - 1):+.1f} %)")
        for q, fmt in COLUMNS
    ]
    cells.append("" if reference is None else f"{deviation(m, reference):.1f} %")
    cells.append("" if rtf is None else f"{rtf:.0f}")
    return f"| {name} | " + " | ".join(cells) + " |"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--motor", choices=["dq", "kloss"], default="dq")
    p.add_argument("--feed", type=float, default=0.2)
    p.add_argument("--steps-ms", type=float, nargs="+", default=[1.0, 2.0, 5.0, 10.0])
    p.add_argument("--no-libcosim", action="store_true")
    p.add_argument("--sampling", action="store_true", help="the monolithic run measured from sampled records")
    a = p.parse_args()
    t_off = 15.0
    if a.sampling:
        sampling(a.motor, a.feed, t_off)
        return
    c = case(a.motor, a.feed, t_off)
    reference = monolithic(a.motor, a.feed, t_off=t_off)
    print(
        f"m_n = 11 kg, feed {a.feed}, {a.motor} motor, supply off at {t_off:g} s; in brackets: against the "
        "monolithic run; real-time factor: simulated time over the wall time of the fmpy loop"
    )
    print()
    print(
        "| run | omega, rad/s | A_x, m | A_y, m | x start-up, m | y start-up, m | alpha start-up, rad | "
        "x coasting, m | y coasting, m | alpha coasting, rad | coasting time, s | largest deviation | "
        "real-time factor |"
    )
    print("|---" * (len(COLUMNS) + 3) + "|")
    print(row("monolithic", reference))
    for derivatives in (True, False):
        coupling = "output derivatives" if derivatives else "hold"
        for h_ms in a.steps_ms:
            print(f"  fmpy master, {coupling}, {h_ms:g} ms ...", file=sys.stderr)
            record, wall = main_job.cosimulate(c, h_ms * 1e-3, derivatives=derivatives)
            rtf = record.column("t")[-1] / wall
            print(
                row(f"fmpy master, {coupling}, {h_ms:g} ms", main_job.summary(record, t_off), reference, rtf),
                flush=True,
            )
    h_ms = max(a.steps_ms)
    print(f"  fmpy master, output derivatives, {h_ms:g} ms, finer after switching ...", file=sys.stderr)
    record, wall = main_job.cosimulate(c, h_ms * 1e-3, fine=True)
    name = (
        f"fmpy master, output derivatives, {h_ms:g} ms, {main_job.FINE_STEP * 1e3:g} ms for "
        f"{main_job.FINE_FOR:g} s after each switching"
    )
    print(row(name, main_job.summary(record, t_off), reference, record.column("t")[-1] / wall), flush=True)
    if a.no_libcosim:
        return
    for h_ms in a.steps_ms:
        print(f"  libcosim, {h_ms:g} ms ...", file=sys.stderr)
        step_ns = int(round(h_ms * 1e6))
        record = libcosim_run.run(step_ns, c["stop"], c["screen"], c["motor"], stop_when_reversed_after=t_off)
        print(row(f"libcosim, {h_ms:g} ms", main_job.summary(record, t_off), reference), flush=True)


if __name__ == "__main__":
    main()
