"""The main job: the SuspendedScreen FMU and the InductionMotor FMU co-simulated (`pair`, on the
fmpy master of `master`) through start-up, steady state, switch-off and coasting to
standstill, with a CSV, a plot with the phases marked and the run-up drawn, and a summary.

    screen-fmu main [--scenario NAME|FILE] [--motor kloss|dq|double-cage] [--feed F] [--unbalance M]
                    [--t-off T] [--stop 120] [--step S] [--hold] [--out DIR]

It writes DIR/main.csv and DIR/main.png (DIR: ./out unless given).

The summary is what the FMUs measure themselves, independently of the communication step
(amplitudes per revolution, speed and transport over the last 2 s before t_off, maxima since
the start and since t_off, the motor's peaks), so the coupling takes the largest step that keeps
it within 1 % of the monolithic run (docs/coupling.md), with the coupling extrapolated by the
FMUs' output derivatives (--hold: a zero-order hold instead). Options left out take the FMUs'
start values (11 kg, feed 0.2, off at 15 s).

Scenarios by name: default, soft-start (V/f ramp over 4 s), braked-stop (DC injection 40 V for
10 s after switch-off), the paper's ten cases paper-<m_n>-<feed>, e.g. paper-20-0.3, and each
preset of data/presets.csv by its name (paper_fit: the screen's preset with the Kloss drive and
the drive constants it was fitted with; docs/paper-reproduction.md). A scenario file is JSON:
{"screen": {start values}, "motor": {start values}, "stop": seconds}; its values override the
options. For soft-start and braked-stop the summary also runs direct-on-line with free coasting
and compares the resonance maxima.
"""

import csv
import sys
from dataclasses import replace

from screen_fmu import main_plot
from screen_fmu.case import DEFAULT, DRIVE_MODELS, Drive, Steps, Supply
from screen_fmu.command_line import out_option, parser, simulated_time
from screen_fmu.errors import ScreenFmuError
from screen_fmu.pair import open_pair, run_up_end
from screen_fmu.paths import fmu_path
from screen_fmu.scenarios import scenario


def parse(argv, prog=None):
    p = parser(prog, __doc__)
    p.add_argument("--scenario", default="default", help="a name (see above) or a JSON file")
    p.add_argument(
        "--motor",
        choices=list(DRIVE_MODELS),
        default=DEFAULT.drive.model,
        help="drive model of the motor FMU: kloss (docs/model.md's characteristic), dq (single cage), "
        "double-cage (the data sheet's starting moment)",
    )
    p.add_argument("--feed", type=float, help="feed mass / m_o (default: the screen FMU's)")
    p.add_argument("--unbalance", type=float, help="m_n in kg: 11 or 20 (default: the screen FMU's)")
    p.add_argument("--t-off", type=float, help="supply off, s (default: the motor FMU's)")
    p.add_argument("--stop", type=float, default=DEFAULT.stop, help="latest stop time, s")
    steps = DEFAULT.steps  # the recommended communication steps
    p.add_argument(
        "--step",
        type=float,
        help=f"communication step throughout, s (default: {1e3 * steps.step:g} ms, and {1e3 * steps.fine_step:g} ms "
        f"for {steps.fine_for:g} s from the start and after each switching of the supply, and through the run-up)",
    )
    p.add_argument("--hold", action="store_true", help="hold the inputs over a step (no output derivatives)")
    out_option(p, "main.csv and main.png")
    return p.parse_args(argv)


def case_of(args):
    """The options' case, then the scenario's own values."""
    derivatives = not args.hold
    steps = Steps(derivatives=derivatives) if args.step is None else Steps.fixed(args.step, derivatives)
    options = replace(DEFAULT, drive=Drive(args.motor), supply=Supply(t_off=args.t_off), steps=steps, stop=args.stop)
    options = options.with_screen(
        {k: v for k, v in (("m_n", args.unbalance), ("feed_ratio", args.feed)) if v is not None}
    )
    try:
        return scenario(args.scenario, options)
    except ValueError as e:
        raise ScreenFmuError(str(e)) from e


def write_csv(record, path):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(record.names)
        w.writerows(record.rows)


def compare(s, reference, changed):
    """The soft start against direct-on-line, the braking against free coasting."""
    phase = "start_up" if "t_ramp" in changed else "coasting"
    against = "direct-on-line" if phase == "start_up" else "free coasting"
    ours, theirs = getattr(s, phase), getattr(reference, phase)
    label = f"{phase.replace('_', '-')} maxima against {against}"
    if ours is None or theirs is None:
        print(f"{label}: not compared: {(s.missing if ours is None else reference.missing)[phase]}")
    else:
        ratios = "  ".join(f"{q} {getattr(ours, q) / getattr(theirs, q):.2f}" for q in ("x", "y", "alpha"))
        print(f"{label}: {ratios} (ratio)")
    if phase == "coasting":
        times = [f"{c.coasting_time:.2f} s" if c.coasting_time is not None else "not at rest" for c in (s, reference)]
        print(f"coasting time: {times[0]} against {times[1]}")
    else:
        print(f"peak stator current: {s.I_peak:.1f} A against {reference.I_peak:.1f} A")


def describe(pair, name):
    c, p = pair.case, pair.screen_parameters
    return (
        f"{name}: m_n = {p['m_n']:g} kg, feed {p['feed_ratio']:g}, {c.drive.model} motor, supply off at {c.t_off:g} s"
    )


def main(argv=None, prog=None):
    args = parse(argv, prog)
    case = case_of(args)
    fmus = fmu_path("SuspendedScreen"), fmu_path("InductionMotor")
    args.out.mkdir(parents=True, exist_ok=True)
    with open_pair(case, *fmus) as pair, simulated_time() as progress:
        record = pair.run(progress)
        s, wall, title, motor = pair.summary(record), pair.wall, describe(pair, args.scenario), pair.motor_parameters
        stepping = pair.stepping
    csv_path, png_path = args.out / "main.csv", args.out / "main.png"
    write_csv(record, csv_path)
    end = run_up_end(record, motor)  # a run-up beyond the fine window ran at the fine step (pair.RUN_UP)
    main_plot.plot(record, s.t_off, motor, case.steps, end, title, png_path)
    print(f"wrote {csv_path}")
    simulated = record.column("t")[-1]
    steps = case.steps
    coupling = "extrapolated with output derivatives" if steps.derivatives else "held"
    longer = f", to {end:.2f} s through the run-up" if end > motor["t_on"] + steps.fine_for else ""
    fine = (
        f" ({steps.fine_step:g} s for {steps.fine_for:g} s after each supply switching{longer})"
        if steps.fine_step
        else ""
    )
    print(
        f"{title}; simulated {simulated:.2f} s in {wall:.2f} s wall of the co-simulation loop "
        f"(real-time factor {simulated / wall:.0f}; the screen's fmi2DoStep {stepping[0]:.2f} s of it, the motor's "
        f"{stepping[1]:.2f} s), step {steps.step:g} s{fine}, inputs {coupling}"
    )
    print(s)
    changed = {k for k in ("t_ramp", "t_dc") if case.motor_values().get(k, 0) > 0}
    if changed:
        plain = replace(case, supply=replace(case.supply, **dict.fromkeys(changed)))
        print("reference run without " + " and ".join(changed) + " ...", file=sys.stderr)
        with open_pair(plain, *fmus) as pair:
            reference = pair.summary(pair.run())
        compare(s, reference, changed)
