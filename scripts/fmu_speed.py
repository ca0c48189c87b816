"""Real-time factors of SuspendedScreen.fmu driven through fmpy in steady operation.

    .venv/bin/python scripts/fmu_speed.py [--fmu PATH] [--step 0.01] [--repeat 3]

For 11 kg / feed 0.001, 11 kg / 0.4 and 20 kg / 0.4 the motor FMU's Kloss law evaluated in Python
(`master.kloss`) closes the
loop at every communication point, held over the step. The start-up, 0 to 8 s, is not timed;
the steady window 8 to 10 s is: its simulated time over the wall time of the master's loop,
the best of `--repeat` runs. `--fmu` takes any build of the FMU, so that two builds compare in
the same minute.
"""

import argparse
import time
from pathlib import Path

import master
import paper_cases

ROOT = Path(__file__).resolve().parent.parent

CASES = [(11.0, 0.001), (11.0, 0.4), (20.0, 0.4)]
WINDOW = (8.0, 10.0)


def window_factor(fmu, m_n, feed, step):
    """Simulated time over wall time of the master's loop in the steady window."""
    screen = master.Slave(str(fmu), "screen", paper_cases.screen_start(m_n, feed))
    marks = {}

    def clock(t):
        for edge in WINDOW:
            if edge not in marks and t >= edge - 0.5 * step:
                marks[edge] = time.perf_counter()

    try:
        master.run(
            screen, master.kloss(ROOT / "target" / "fmu" / "InductionMotor.fmu"), WINDOW[1], step, progress=clock
        )
    finally:
        screen.close()
    return (WINDOW[1] - WINDOW[0]) / (marks[WINDOW[1]] - marks[WINDOW[0]])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu", type=Path, default=ROOT / "target" / "fmu" / "SuspendedScreen.fmu")
    p.add_argument("--step", type=float, default=0.01, help="communication step, s")
    p.add_argument("--repeat", type=int, default=3)
    args = p.parse_args()
    for m_n, feed in CASES:
        best = max(window_factor(args.fmu, m_n, feed, args.step) for _ in range(args.repeat))
        print(f"m_n {m_n:g} kg, feed {feed:g}, step {args.step:g} s: real-time factor {best:.0f}")


if __name__ == "__main__":
    main()
