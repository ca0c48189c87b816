"""The SuspendedScreen FMU and the InductionMotor FMU co-simulated through a `case.Case`: from
rest to the first reversal of omega after the switch-off (or the case's stop time).

    with open_pair(DEFAULT) as pair:
        record = pair.run()
        print(pair.summary(record))

The fine step after the switch-on lasts until the vibrator reaches RUN_UP of the synchronous
speed, if that is later than the fine window's end: the run-up, the passage through the
suspension's resonances, is then sampled at the fine step throughout (the main job's run-up
panel), and a start-up that ends within the window runs on the schedule unchanged.
"""

import contextlib
import math
import time
from dataclasses import replace

import numpy as np

from screen_fmu import master
from screen_fmu.case import schedule
from screen_fmu.slave import Slave, close_all, start_values
from screen_fmu.summary import RUN_UP, Summary


def synchronous_speed(motor):
    """|omega_s| of the motor's parameters by name, rad/s: 2·pi·f/p."""
    return 2 * math.pi * motor["f"] / motor["p"]


def run_up_end(record, motor):
    """The first instant of `record` at which |omega| reaches RUN_UP of the synchronous speed of
    the motor's parameters (nan: never)."""
    t, omega = record.column("t"), np.abs(record.column("omega"))
    reached = np.nonzero(omega >= RUN_UP * synchronous_speed(motor))[0]
    return float(t[reached[0]]) if len(reached) else float("nan")


class Pair:
    """Both FMUs instantiated with a case's start values (the case's switch-off time resolved
    from the motor's defaults where it leaves it to them): the case's FMUs, or those given."""

    def __init__(self, case, screen_fmu=None, motor_fmu=None):
        case = replace(case, fmu=screen_fmu or case.fmu, motor_fmu=motor_fmu or case.motor_fmu)
        screen_fmu, motor_fmu = case.screen_path(), case.motor_path()
        self.case = case.resolved(start_values(motor_fmu))
        self.screen_parameters = self.case.screen_parameters(screen_fmu)
        self.motor_parameters = {**start_values(motor_fmu), **self.case.motor_values()}
        self.motor_defaults = start_values(motor_fmu)
        # the motor first: the supply program is its own, and the screen's t_since follows t_off
        self.motor = Slave(motor_fmu, "motor", self.case.motor_values())
        try:
            self.screen = Slave(screen_fmu, "screen", self.case.screen_values())
        except BaseException:
            self.motor.close(quietly=True)
            raise
        self.wall = None  # the wall time of the last run's co-simulation loop, s
        self.stepping = None  # of it, the time in each FMU's fmi2DoStep: (screen, motor), s

    def points(self, case=None):
        """The communication points of the pair's case (or of `case`, another of the same FMUs)."""
        c = case or self.case
        return schedule(c.stop, c.steps, c.motor_values(), self.motor_defaults)

    def run(self, progress=None, extra=()):
        """The co-simulation's Record (`master.run`'s columns and the screen's outputs `extra`);
        its loop's wall time in `wall`."""
        steps = self.case.steps
        run = self.cosimulation(progress, extra)
        clock, stepping = time.perf_counter(), (self.screen.stepping, self.motor.stepping)
        if steps.fine_step is not None and steps.fine_run_up:
            self._fine_run_up(run)
        record = run.go(stop_when_reversed_after=self.case.t_off)
        self.wall = time.perf_counter() - clock
        self.stepping = (self.screen.stepping - stepping[0], self.motor.stepping - stepping[1])
        return record

    def cosimulation(self, progress=None, extra=()):
        """The pair's `master.Cosimulation` over the case's communication points, at the start."""
        steps = self.case.steps
        return master.Cosimulation(self.screen, self.motor, self.points(), steps.derivatives, 1, extra, progress)

    def _fine_run_up(self, run):
        """Pauses at the end of the fine window after the switch-on; if the run-up has not
        ended there, goes on at the fine step to its end (or the switch-off) and from there on
        the schedule's coarse step to the switch-off and the schedule after it."""
        # to the switch-off, or to the stop if that comes first
        steps, t_off = self.case.steps, min(self.case.t_off, self.case.stop)
        window_end = self.motor_parameters["t_on"] + steps.fine_for
        target = RUN_UP * synchronous_speed(self.motor_parameters)
        if window_end >= t_off:
            return
        run.go(pause_when=lambda t, omega: t >= window_end - 1e-9)
        # ended at a recorded point, or at the paused one (not yet recorded)
        ended = not math.isnan(run_up_end(run.record, self.motor_parameters))
        if ended or abs(run.values[run.omega_index]) >= target:
            return
        after_off = run.points[run.points > t_off + 1e-9]
        now = float(run.points[run.k])
        fine = now + steps.fine_step * np.arange(1, int(round((t_off - now) / steps.fine_step)) + 1)
        run.reschedule(np.concatenate([run.points[: run.k + 1], fine, after_off]))
        run.go(pause_when=lambda t, omega: abs(omega) >= target or t >= t_off - 1e-9)
        now = float(run.points[run.k])
        coarse = master.segment(now, t_off, steps.step) if t_off - now > 1e-9 else []
        run.reschedule(np.concatenate([run.points[: run.k + 1], coarse, after_off]))

    def summary(self, record):
        """What the run measured (`summary.Summary`), and what it did not."""
        run_up = run_up_end(record, self.motor_parameters)
        return Summary.of(record, self.case.t_off, self.screen_parameters, self.case.drive.model, run_up)

    def close(self, quietly=False):
        close_all([self.screen, self.motor], quietly)


@contextlib.contextmanager
def open_pair(case, screen_fmu=None, motor_fmu=None):
    """The `Pair` of `case` (its FMUs unless given), closed after; an error while closing
    after an error of the run does not hide that one."""
    pair = Pair(case, screen_fmu, motor_fmu)
    try:
        yield pair
    except BaseException:
        pair.close(quietly=True)
        raise
    pair.close()
