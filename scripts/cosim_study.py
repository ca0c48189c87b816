"""The effect of the communication step: the two FMUs co-simulated by the fmpy master
(scripts/master.py) at 2 ms, 1 ms and 0.2 ms and by libcosim at 1 ms, against the monolithic
run with the motor inside the screen's integrator (no communication step). Prints a Markdown
table of the steady speed and amplitudes, the start-up and coasting maxima and the coasting time.

    python scripts/cosim_study.py [--motor dq|kloss] [--feed 0.2] [--steps-ms 2 1 0.2]
"""

import argparse
import csv
import io
import subprocess
import sys
from pathlib import Path

import libcosim_run
import main as main_job
import master

ROOT = Path(__file__).resolve().parent.parent
COLUMNS = [("omega", "{:.3f}"), ("A_x", "{:.5f}"), ("A_y", "{:.5f}"), ("x_start_up", "{:.5f}"), ("y_start_up", "{:.5f}"),
           ("alpha_start_up", "{:.5f}"), ("x_coasting", "{:.5f}"), ("y_coasting", "{:.5f}"),
           ("alpha_coasting", "{:.5f}"), ("coasting_time", "{:.2f}")]


def monolithic(motor, feed=0.2, unbalance=11.0, t_off=15.0, stop=None):
    """The monolithic reference as a master.Record (examples/monolithic.rs, built by cargo)."""
    command = ["cargo", "run", "--release", "--quiet", "-p", "induction-motor-fmu", "--example", "monolithic", "--",
               "--drive", motor, "--feed", str(feed), "--unbalance", str(unbalance), "--t-off", str(t_off)]
    if stop is not None:
        command += ["--stop", str(stop)]
    out = subprocess.run(command, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    rows = list(csv.reader(io.StringIO(out)))
    return master.Record(rows[0], [[float(v) for v in r] for r in rows[1:]])


def measures(record, t_off):
    """Steady state over the 2 s before t_off, maxima, coasting time (scripts/measure.py)."""
    steady_part = master.Record(record.names, [r for r in record.rows if r[0] <= t_off])
    return {**main_job.measure.steady(steady_part, 2.0), **main_job.measure.transient(record, t_off)}


def case(motor, feed, t_off=15.0, stop=None):
    """The start values of the main job's default case with this motor."""
    args = main_job.parse(["--motor", motor, "--feed", str(feed), "--t-off", str(t_off)])
    c = main_job.scenario(args)
    if stop is not None:
        c["stop"] = stop
    return c


def row(name, m, reference=None):
    cells = [fmt.format(m[q]) + ("" if reference is None else f" ({100 * (m[q] / reference[q] - 1):+.1f} %)")
             for q, fmt in COLUMNS]
    return f"| {name} | " + " | ".join(cells) + " |"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--motor", choices=["dq", "kloss"], default="dq")
    p.add_argument("--feed", type=float, default=0.2)
    p.add_argument("--steps-ms", type=float, nargs="+", default=[2.0, 1.0, 0.2])
    a = p.parse_args()
    t_off = 15.0
    c = case(a.motor, a.feed, t_off)
    reference = measures(monolithic(a.motor, a.feed, t_off=t_off), t_off)
    print(f"m_n = 11 kg, feed {a.feed}, {a.motor} motor, supply off at {t_off:g} s; in brackets: against the monolithic run")
    print()
    print("| run | omega, rad/s | A_x, m | A_y, m | x start-up, m | y start-up, m | alpha start-up, rad | x coasting, m | "
          "y coasting, m | alpha coasting, rad | coasting time, s |")
    print("|---" * (len(COLUMNS) + 1) + "|")
    print(row("monolithic", reference))
    for h_ms in a.steps_ms:
        print(f"  fmpy master, {h_ms:g} ms ...", file=sys.stderr)
        record = main_job.cosimulate(c, h_ms * 1e-3)
        print(row(f"fmpy master, {h_ms:g} ms", measures(record, t_off), reference), flush=True)
    print("  libcosim, 1 ms ...", file=sys.stderr)
    record = libcosim_run.run(1_000_000, c["stop"], c["screen"], c["motor"], stop_when_reversed_after=t_off)
    print(row("libcosim, 1 ms", measures(record, t_off), reference))


if __name__ == "__main__":
    main()
