"""The effect of the communication step: the two FMUs co-simulated by the fmpy master
(`screen_fmu.master`) with the inputs held (zero-order hold) and extrapolated with the FMUs'
output derivatives, and by libcosim (`screen_fmu.libcosim`, which sends no input
derivatives), against the monolithic run with the motor inside the screen's integrator (no
communication step). Every figure is what the FMUs measure themselves (the screen's running
measures, sampled every 0.25 ms from its dense output; the monolithic run's are the same code).
Prints a Markdown table of the steady speed and amplitudes, the start-up and coasting maxima,
the coasting time, the largest deviation and the real-time factor of the fmpy loop.

    screen-fmu communication-step [--motor dq|kloss] [--feed F] [--steps-ms 1 2 5 10] [--no-libcosim]
    screen-fmu communication-step --sampling [--motor dq|kloss]

The case is the default case (`case.DEFAULT`) with the motor and the feed given.
--sampling measures instead the monolithic run itself from records sampled every 0.25 to 2 ms
(`screen_fmu.measure`, as a master's record of its communication points is measured) and shows
the per-revolution amplitudes of y in the window, which fall in two groups. The monolithic run
is examples/monolithic.rs of crates/screen-studies, run by cargo: the study needs a checkout with
the Rust toolchain (and libcosimpy, the libcosim extra, unless --no-libcosim).
"""

import csv
import io
import json
import subprocess
import sys
from dataclasses import replace

import numpy as np

from screen_fmu import libcosim, master, measure
from screen_fmu.case import DEFAULT, Drive, Steps, Supply
from screen_fmu.command_line import checkout_with_cargo, parser
from screen_fmu.pair import open_pair
from screen_fmu.paths import fmu_path
from screen_fmu.slave import start_values
from screen_fmu.summary import MAXIMA, WINDOW, Summary

# The summary figures of the table (`Summary.flat`'s names) with their formats.
COLUMNS = [("omega", "{:.3f}"), *((q, "{:.5f}") for q in ("A_x", "A_y", *MAXIMA)), ("coasting_time", "{:.2f}")]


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
    root = checkout_with_cargo("screen-fmu communication-step")
    return subprocess.run(command, cwd=root, check=True, stdout=subprocess.PIPE, text=True).stdout


def monolithic(case):
    """The monolithic reference's summary figures (the screen's running measures) of `case`
    (its machine, drive model, switch-off and stop time; a `pair.Pair`'s resolved case)."""
    screen = case.screen_parameters()
    options = ["--feed", str(screen["feed_ratio"]), "--unbalance", str(screen["m_n"]), "--t-off", str(case.t_off)]
    return json.loads(monolithic_output(case.drive.model, *options, "--summary", "--stop", str(case.stop)))


def sampling(motor, feed, t_off):
    """The steady amplitudes of the monolithic run measured from records of several sampling
    intervals, and its per-revolution amplitudes of y split at their largest gap."""
    print("| record sampled every | A_x, m | A_y, m | per-revolution A_y: lower group, m (revolutions) | upper group |")
    print("|---|---|---|---|---|")
    for sample in (2.5e-4, 5e-4, 1e-3, 2e-3):
        out = monolithic_output(motor, "--feed", str(feed), "--stop", str(t_off), "--sample", str(sample))
        rows = list(csv.reader(io.StringIO(out)))
        record = master.Record(rows[0], [[float(v) for v in r] for r in rows[1:]])
        s = measure.steady(record, WINDOW)
        t = record.column("t")
        sel = t >= t_off - WINDOW - 1e-9
        a = np.sort(measure.amplitudes_per_revolution(t[sel], record.column("phi")[sel], record.column("y")[sel]))
        cut = int(np.argmax(np.diff(a))) + 1
        groups = [f"{g.mean():.6f} ({len(g)})" for g in (a[:cut], a[cut:])]
        print(f"| {sample * 1e3:g} ms | {s['A_x']:.6f} | {s['A_y']:.6f} | {groups[0]} | {groups[1]} |", flush=True)


def case(motor, feed=None, t_off=None, stop=None):
    """The main job's default case with this motor (and feed, switch-off and stop time if
    given), its switch-off resolved from the motor FMU's start values."""
    c = replace(DEFAULT, drive=Drive(motor), supply=Supply(t_off=t_off), stop=stop or DEFAULT.stop)
    c = c.with_screen({"feed_ratio": feed} if feed is not None else {})
    return c.resolved(start_values(fmu_path("InductionMotor")))


def fmpy(c, steps):
    """The summary figures of the fmpy master's run of case `c` with `steps`, and its real-time factor."""
    with open_pair(replace(c, steps=steps), fmu_path("SuspendedScreen"), fmu_path("InductionMotor")) as pair:
        record = pair.run()
        return pair.summary(record).flat(), record.column("t")[-1] / pair.wall


def on_libcosim(c, step_ns):
    """The summary figures of libcosim's run of case `c` at `step_ns`."""
    record = libcosim.run(step_ns, c.stop, c.screen_values(), c.motor_values(), stop_when_reversed_after=c.t_off)
    return Summary.of(record, c.t_off, c.screen_parameters(), c.drive.model).flat()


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


def main(argv=None, prog=None):
    p = parser(prog, __doc__)
    p.add_argument("--motor", choices=["dq", "kloss"], default="dq")
    p.add_argument("--feed", type=float, help="feed mass / m_o (default: the screen FMU's)")
    p.add_argument("--steps-ms", type=float, nargs="+", default=[1.0, 2.0, 5.0, 10.0])
    p.add_argument("--no-libcosim", action="store_true")
    p.add_argument("--sampling", action="store_true", help="the monolithic run measured from sampled records")
    a = p.parse_args(argv)
    checkout_with_cargo(prog)
    c = case(a.motor, a.feed)
    screen = c.screen_parameters()
    if a.sampling:
        sampling(a.motor, screen["feed_ratio"], c.t_off)
        return
    reference = monolithic(c)
    print(
        f"m_n = {screen['m_n']:g} kg, feed {screen['feed_ratio']:g}, {a.motor} motor, supply off at {c.t_off:g} s; "
        "in brackets: against the monolithic run; real-time factor: simulated time over the wall time of the fmpy loop"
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
            figures, rtf = fmpy(c, Steps.fixed(h_ms * 1e-3, derivatives))
            print(row(f"fmpy master, {coupling}, {h_ms:g} ms", figures, reference, rtf), flush=True)
    steps = Steps(step=max(a.steps_ms) * 1e-3)
    print(f"  fmpy master, output derivatives, {steps.step:g} s, finer after switching ...", file=sys.stderr)
    figures, rtf = fmpy(c, steps)
    name = (
        f"fmpy master, output derivatives, {steps.step * 1e3:g} ms, {steps.fine_step * 1e3:g} ms for "
        f"{steps.fine_for:g} s after each switching and through the run-up"
    )
    print(row(name, figures, reference, rtf), flush=True)
    if a.no_libcosim:
        return
    for h_ms in a.steps_ms:
        print(f"  libcosim, {h_ms:g} ms ...", file=sys.stderr)
        print(row(f"libcosim, {h_ms:g} ms", on_libcosim(c, int(round(h_ms * 1e6))), reference), flush=True)
