"""The main job: the SuspendedScreen FMU and the InductionMotor FMU co-simulated (fmpy master,
scripts/master.py) through start-up, steady state, switch-off and coasting to standstill,
with a CSV, a plot with the phases marked, and a summary.

    python scripts/main.py [--scenario NAME|FILE] [--motor kloss|dq|double-cage] [--feed 0.2] [--unbalance 11]
                           [--t-off 15] [--stop 120] [--step S] [--hold] [--out out]

The summary is what the FMUs measure themselves, independently of the communication step
(amplitudes per revolution, speed and transport over the last 2 s before t_off, maxima since
the start and since t_off, the motor's peaks), so the coupling takes the largest step that keeps
it within 1 % of the monolithic run (README, "The communication step"), with the coupling
extrapolated by the FMUs' output derivatives (--hold: a zero-order hold instead).

Scenarios by name: default (11 kg, feed 0.2), soft-start (V/f ramp over 4 s), braked-stop (DC
injection 40 V for 10 s after switch-off), the paper's ten cases paper-<m_n>-<feed>, e.g.
paper-20-0.3, and paper_fit: the screen's preset of that name with the Kloss drive and the drive
constants it was fitted with (data/presets.csv; docs/paper-reproduction.md). A scenario file is
JSON: {"screen": {start values}, "motor": {start values}, "stop": seconds}; its values override
the options. For soft-start and braked-stop the summary also runs direct-on-line with free
coasting and compares the resonance maxima.
"""

import argparse
import csv
import json
import sys
import time
from pathlib import Path

import numpy as np

import master
import measure
import paper_cases
import paper_data
import plotting
from reproduction import preset

ROOT = Path(__file__).resolve().parent.parent
FMU = ROOT / "target" / "fmu"
PAPER_CASES = [(m_n, feed) for m_n in paper_data.UNBALANCES for feed in paper_data.FEEDS]
# The communication step (README, "The communication step"), s, and the finer step over
# FINE_FOR seconds after each switching instant of the supply program, where the dq model's
# electrical transients (50 Hz at switch-on and off, the jolt of DC injection) are.
STEP = 1e-2
FINE_STEP, FINE_FOR = 1e-3, 0.5
# What each named scenario changes in the motor's start values.
NAMED = {"default": {}, "soft-start": {"t_ramp": 4.0}, "braked-stop": {"t_dc": 10.0, "U_dc": 40.0}}
# The screen FMU's `preset` codes of the presets of data/presets.csv.
PRESETS = {"paper_fit": 1}


def preset_scenario(name):
    """A preset: the screen's code, and the Kloss drive with the preset's motor rows."""
    motor = preset.mod_of(name)["drive"]
    return {"screen": {"preset": PRESETS[name]}, "motor": {"drive_model": master.DRIVE_MODELS["kloss"], **motor}}


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenario", default="default", help="a name (see above) or a JSON file")
    p.add_argument(
        "--motor",
        choices=list(master.DRIVE_MODELS),
        default="double-cage",
        help="drive model of the motor FMU: kloss (docs/model.md's characteristic), dq (single cage), "
        "double-cage (the data sheet's starting moment)",
    )
    p.add_argument("--feed", type=float, default=0.2, help="feed mass / m_o")
    p.add_argument("--unbalance", type=float, default=11.0, help="m_n in kg: 11 or 20")
    p.add_argument("--t-off", type=float, default=15.0, help="supply off, s")
    p.add_argument("--stop", type=float, default=120.0, help="latest stop time, s")
    p.add_argument(
        "--step",
        type=float,
        help="communication step throughout, s (default: 10 ms, and 1 ms for 0.5 s "
        "after each switching of the supply)",
    )
    p.add_argument("--hold", action="store_true", help="hold the inputs over a step (no output derivatives)")
    p.add_argument("--out", type=Path, default=ROOT / "out", help="folder for the CSV and the PNG")
    return p.parse_args(argv)


def scenario(args):
    """Start values of both FMUs and the stop time: the options, then the scenario's own."""
    m_n, feed = args.unbalance, args.feed
    motor = {"drive_model": master.DRIVE_MODELS[args.motor], "t_off": args.t_off}
    name = args.scenario
    extra = {"screen": {}, "motor": {}}
    if name.startswith("paper-"):
        m_n, feed = (float(v) for v in name[len("paper-") :].split("-"))
        if (m_n, feed) not in PAPER_CASES:
            sys.exit(f"{name}: not one of the paper's cases {PAPER_CASES}")
    elif name in NAMED:
        extra["motor"] = NAMED[name]
    elif name in PRESETS:
        extra = preset_scenario(name)
    elif Path(name).is_file():
        extra = {"screen": {}, "motor": {}, **json.loads(Path(name).read_text())}
    else:
        sys.exit(f"unknown scenario {name!r}: {', '.join([*NAMED, *PRESETS])}, paper-<m_n>-<feed> or a JSON file")
    # The screen's second maxima count from the switch-off: the coasting maxima.
    screen = {**paper_cases.screen_start(m_n, feed), "t_since": motor["t_off"]}
    screen.update(extra["screen"])
    motor.update(extra["motor"])
    return {"screen": screen, "motor": motor, "stop": float(extra.get("stop", args.stop))}


def progress_bar(stop):
    last = [0.0]

    def show(t):
        if t - last[0] >= 1.0 or t >= stop:
            last[0] = t
            print(f"\r  simulated {t:6.1f} s", end="", file=sys.stderr, flush=True)

    return show


def switching_instants(motor):
    """When the supply program of the motor's start values switches, s."""
    t_off = motor["t_off"]
    t_dc = motor.get("t_dc", 0.0)
    return [motor.get("t_on", 0.0), t_off] + ([t_off + t_dc] if t_dc > 0 else [])


def cosimulate(case, step, progress=None, derivatives=True, fine=False):
    """The two FMUs from rest to the first reversal after switch-off (or the stop time), and
    the wall time of the co-simulation loop alone, s. With `fine`, the coupling takes FINE_STEP
    after each switching instant of the supply."""
    screen = master.Slave(str(FMU / "SuspendedScreen.fmu"), "screen", case["screen"])
    motor = master.Slave(str(FMU / "InductionMotor.fmu"), "motor", case["motor"])
    points = master.grid(
        case["stop"], step, *((FINE_STEP, switching_instants(case["motor"]), FINE_FOR) if fine else ())
    )
    try:
        clock = time.perf_counter()
        record = master.run(
            screen,
            motor,
            case["stop"],
            step,
            case["motor"]["t_off"],
            progress=progress,
            derivatives=derivatives,
            points=points,
        )
        return record, time.perf_counter() - clock
    finally:
        screen.close()
        motor.close()


def summary(record, t_off, screen=None):
    """What the FMUs measured: the steady state over the 2 s before t_off and the start-up maxima
    as read at t_off, the coasting maxima and the motor's peaks at the end, the coasting time; the
    throw number with the screen's start values `screen` (over its FMU's defaults)."""
    t = record.column("t")
    at_off, end = int(np.nonzero(t <= t_off + 1e-9)[0][-1]), len(t) - 1

    def read(name, row):
        return float(record.column(name)[row])

    r = {
        "A_x": read("A_x", at_off),
        "A_y": read("A_y", at_off),
        "omega": read("omega_mean", at_off),
        "v_transport": read("v_transport_mean", at_off),
        "coasting_time": float(t[end] - t_off),
    }
    r["k_p"] = measure.throw_number(
        r["A_y"], r["omega"], {**master.defaults(FMU / "SuspendedScreen.fmu"), **(screen or {})}
    )
    for q in ("x", "y", "alpha"):
        r[f"{q}_start_up"] = read(f"{q}_max", at_off)
        r[f"{q}_coasting"] = read(f"{q}_max_since", end)
    if "drive_M_peak" in record.names:
        r["M_peak"], r["I_peak"] = read("drive_M_peak", end), read("drive_I_s_peak", end)
    return r


def run_up_end(t, omega, t_off):
    """The first instant the speed reaches 95 % of its steady value: the end of start-up."""
    steady = np.abs(omega[(t > t_off - 2) & (t <= t_off)]).mean()
    reached = np.nonzero((np.abs(omega) >= 0.95 * steady) & (t < t_off))[0]
    return t[reached[0]] if len(reached) else t_off


def plot(record, t_off, title, path):
    """What the FMUs measure, faithful at any communication step: the speed, the amplitudes of
    each vibrator revolution and the running maxima of the deviations from rest."""
    t = record.column("t")
    end = run_up_end(t, record.column("omega"), t_off)
    fig, axes = plotting.pyplot().subplots(4, 1, sharex=True, figsize=(10, 9))
    panels = [
        ([("omega", "omega")], "omega [rad/s]"),
        ([("A_x_rev", "x"), ("A_y_rev", "y")], "amplitude per revolution [m]"),
        ([("x_max", "|x - x0|"), ("y_max", "|y - y0|")], "largest deviation [m]"),
        ([("alpha_max", "|alpha - alpha0|")], "largest deviation [rad]"),
    ]
    phases = [
        ((t[0], end), "tab:orange", "start-up"),
        ((end, t_off), "tab:green", "steady state"),
        ((t_off, t[-1]), "tab:blue", "switch-off, coasting"),
    ]
    for ax, (curves, label) in zip(axes, panels):
        for (name, legend), color in zip(curves, ("k", "tab:red")):
            ax.plot(t, record.column(name), lw=0.8, color=color, label=legend)
        ax.set_ylabel(label)
        for (a, b), color, phase in phases:
            ax.axvspan(a, b, color=color, alpha=0.12, label=phase if ax is axes[0] else None)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(title)
    plotting.save(fig, path)


def write_csv(record, path):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(record.names)
        w.writerows(record.rows)


def report(s, t_off):
    print(
        f"steady ({t_off - 2:g} s to {t_off:g} s): A_x = {s['A_x']:.5f} m  A_y = {s['A_y']:.5f} m  "
        f"omega = {s['omega']:.2f} rad/s  k_p = {s['k_p']:.2f}  v_transport = {s['v_transport']:.3f} m/s"
    )
    print(
        "start-up maxima: x = {x_start_up:.5f} m  y = {y_start_up:.5f} m  alpha = {alpha_start_up:.5f} rad".format(**s)
    )
    print(
        "coasting maxima: x = {x_coasting:.5f} m  y = {y_coasting:.5f} m  alpha = {alpha_coasting:.5f} rad".format(**s)
    )
    print(f"coasting time: {s['coasting_time']:.2f} s")
    print(
        f"peak motor moment: {s['M_peak']:.1f} N.m  peak stator current: {s['I_peak']:.1f} A"
        + ("  (the Kloss law has no current)" if s["I_peak"] == 0 else "")
    )


def compare(s, reference, motor):
    """The soft start against direct-on-line, the braking against free coasting."""
    phase = "start_up" if "t_ramp" in motor else "coasting"
    against = "direct-on-line" if phase == "start_up" else "free coasting"
    ratios = "  ".join(f"{q} {s[f'{q}_{phase}'] / reference[f'{q}_{phase}']:.2f}" for q in ("x", "y", "alpha"))
    print(f"{phase.replace('_', '-')} maxima against {against}: {ratios} (ratio)")
    if phase == "coasting":
        print(f"coasting time: {s['coasting_time']:.2f} s against {reference['coasting_time']:.2f} s")
    else:
        print(f"peak stator current: {s['I_peak']:.1f} A against {reference['I_peak']:.1f} A")


def main(argv=None):
    args = parse(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    case = scenario(args)
    t_off = case["motor"]["t_off"]
    motor_name = [k for k, v in master.DRIVE_MODELS.items() if v == case["motor"]["drive_model"]][0]
    step = args.step or STEP
    derivatives = not args.hold
    record, wall = cosimulate(case, step, progress_bar(case["stop"]), derivatives, fine=args.step is None)
    print(file=sys.stderr)
    csv_path, png_path = args.out / "main.csv", args.out / "main.png"
    write_csv(record, csv_path)
    title = (
        f"{args.scenario}: m_n = {case['screen']['m_n']:g} kg, feed {case['screen']['feed_ratio']:g}, "
        f"{motor_name} motor, supply off at {t_off:g} s"
    )
    plot(record, t_off, title, png_path)
    s = summary(record, t_off, case["screen"])
    print(f"wrote {csv_path}")
    simulated = record.column("t")[-1]
    coupling = "extrapolated with output derivatives" if derivatives else "held"
    fine = f" ({FINE_STEP:g} s for {FINE_FOR:g} s after each supply switching)" if args.step is None else ""
    print(
        f"{title}; simulated {simulated:.2f} s in {wall:.2f} s wall of the co-simulation loop "
        f"(real-time factor {simulated / wall:.0f}), step {step:g} s{fine}, inputs {coupling}"
    )
    report(s, t_off)
    changed = {k for k in ("t_ramp", "t_dc") if case["motor"].get(k, 0) > 0}
    if changed:
        plain = {**case, "motor": {k: v for k, v in case["motor"].items() if k not in changed}}
        print("reference run without " + " and ".join(changed) + " ...", file=sys.stderr)
        compare(
            s,
            summary(cosimulate(plain, step, derivatives=derivatives, fine=args.step is None)[0], t_off, case["screen"]),
            {k: case["motor"][k] for k in changed},
        )


if __name__ == "__main__":
    main()
