"""Real-time factors of SuspendedScreen.fmu driven through fmpy in steady operation.

    screen-fmu fmu-speed [--fmu PATH] [--step S] [--repeat 3]

For 11 kg / feed 0.001, 11 kg / 0.4 and 20 kg / 0.4 the motor FMU's Kloss law (its drive_model 1)
closes the loop at every communication point, held over the step; the time is both FMUs'. The
start-up, 0 to 8 s, is not timed; the steady window 8 to 10 s is: its simulated time over the wall
time of the master's loop,
the best of `--repeat` runs. `--fmu` takes any build of the FMU, so that two builds compare in
the same minute. The step is the recommended coupling's (`case.Steps().step`) unless given.
"""

import sys
import time
from pathlib import Path

from tqdm import tqdm

from screen_fmu import master, paper
from screen_fmu.case import DRIVE_MODELS, Steps
from screen_fmu.command_line import parser
from screen_fmu.paths import fmu_path
from screen_fmu.slave import Slave

CASES = [(11.0, 0.001), (11.0, 0.4), (20.0, 0.4)]
WINDOW = (8.0, 10.0)


def window_factor(fmu, m_n, feed, step):
    """Simulated time over wall time of the master's loop in the steady window."""
    screen = Slave(fmu, "screen", paper.screen_start(m_n, feed))
    # the supply never off within the run
    motor = Slave(fmu_path("InductionMotor"), "motor", {"drive_model": DRIVE_MODELS["kloss"], "t_off": 2 * WINDOW[1]})
    marks = {}

    def clock(t):
        for edge in WINDOW:
            if edge not in marks and t >= edge - 0.5 * step:
                marks[edge] = time.perf_counter()

    try:
        master.run(screen, motor, WINDOW[1], step, progress=clock)
    finally:
        screen.close()
        motor.close()
    return (WINDOW[1] - WINDOW[0]) / (marks[WINDOW[1]] - marks[WINDOW[0]])


def main(argv=None, prog=None):
    p = parser(prog, __doc__)
    p.add_argument("--fmu", type=Path, default=None, help="the SuspendedScreen FMU (default: the one found)")
    p.add_argument("--step", type=float, default=Steps().step, help="communication step, s")
    p.add_argument("--repeat", type=int, default=3, help="runs per case, the best counted")
    args = p.parse_args(argv)
    fmu = args.fmu or fmu_path("SuspendedScreen")
    with tqdm(total=len(CASES) * args.repeat, desc="runs", unit="run", file=sys.stderr) as bar:
        for m_n, feed in CASES:
            factors = []
            for _ in range(args.repeat):
                factors.append(window_factor(fmu, m_n, feed, args.step))
                bar.update(1)
            bar.write(f"m_n {m_n:g} kg, feed {feed:g}, step {args.step:g} s: real-time factor {max(factors):.0f}")
