"""A fixed-step co-simulation master over fmpy: the screen FMU and a drive.

The drive moment and the vibrator speed form an algebraic loop across the FMU boundary. It is
broken the Jacobi way:

1. At each communication point t_k the screen goes first: its speed omega(t_k) is a state (no
   direct feedthrough from M), so it is known without the drive.
2. The drive reads omega(t_k) and gives M(t_k). The Kloss law has a direct feedthrough and
   answers M(omega(t_k)); the dq model's M depends on its fluxes only.
3. Both step over [t_k, t_k + h] independently of each other, with their inputs either held at
   the t_k values (zero-order hold), or, with `derivatives=True`, extrapolated linearly with the
   other FMU's own output derivative (fmi2GetRealOutputDerivatives -> fmi2SetRealInputDerivatives:
   d omega/dt of the screen, dM/dt of the drive).

The error of the hold is of first order in h, that of the extrapolation of second order;
`screen_fmu.studies.communication_step` shows both against the monolithic run
(crates/screen-studies/examples/monolithic.rs). A drive is either an FMU with input `omega`
and output `M` (connected name to name) or a Python function of (t, omega). The FMUs are
`slave.Slave`s (or a `slave.Held` speed in the screen's place).
"""

from dataclasses import dataclass, field

import numpy as np

from screen_fmu.layout import Layout
from screen_fmu.slave import Slave


@dataclass
class Record:
    """Samples of the co-simulation, one row per communication point."""

    names: list
    rows: list = field(default_factory=list)
    # np.array(rows), made again only when rows were appended since (they are only appended):
    # the summary reads a dozen columns of one record. Read-only, as every caller shares it.
    _array: np.ndarray | None = field(default=None, init=False, repr=False, compare=False)

    def array(self):
        if self._array is None or len(self._array) != len(self.rows):
            self._array = np.array(self.rows)
            self._array.flags.writeable = False
        return self._array

    def column(self, name):
        return self.array()[:, self.names.index(name)]


# The screen's body and vibrator outputs recorded at each point; then its layers' positions
# (`screen_outputs`, as many as the FMU's layout has).
BODY_OUTPUTS = ["x", "y", "alpha", "phi", "omega", "v_transport"]
# What the screen measures itself, independently of the communication step (every 0.25 ms from
# its dense output): over the last 2 s, and maxima since the start and since its t_since.
SCREEN_MEASURES = [
    "A_x",
    "A_y",
    "A_x_rev",
    "A_y_rev",
    "omega_mean",
    "v_transport_mean",
    "x_max",
    "y_max",
    "alpha_max",
    "x_max_since",
    "y_max_since",
    "alpha_max_since",
]
DRIVE_OUTPUTS = ["M", "I_s", "P_el", "M_peak", "I_s_peak"]


def screen_outputs(names):
    """The outputs the master records of a screen with the variables `names`: the body's, its
    layers' positions x_layer<i> (`layout.Layout`) and its measures, those it has."""
    layers = Layout.of(names).layer_positions() if "x_layer1" in names else []
    return [n for n in BODY_OUTPUTS + layers + SCREEN_MEASURES if n in names]


def grid(stop_time, step, fine_step=None, fine_from=(), fine_for=0.0):
    """Communication points from 0 to `stop_time`: every `step`, and every `fine_step` over
    `fine_for` seconds from each instant of `fine_from` (where a drive's supply switches)."""
    if fine_step is None:
        return np.arange(int(round(stop_time / step)) + 1) * step
    edges = sorted({0.0, stop_time} | {t for s in fine_from for t in (s, s + fine_for) if 0.0 < t < stop_time})
    points = [0.0]
    for a, b in zip(edges[:-1], edges[1:]):
        fine = any(s <= a < s + fine_for for s in fine_from)
        points.extend(segment(a, b, fine_step if fine else step))
    return np.array(points)


def segment(a, b, h):
    """The points after `a` up to `b`, evenly spaced, the whole number of steps nearest to `h` apart."""
    n = max(1, int(round((b - a) / h)))
    return a + (b - a) * np.arange(1, n + 1) / n


def run(
    screen,
    drive,
    stop_time,
    step,
    stop_when_reversed_after=None,
    every=1,
    progress=None,
    derivatives=False,
    points=None,
    extra=(),
    stop_when=None,
):
    """Steps `screen` (a Slave, or a Held speed) and `drive` (a Slave or a function (t, omega) -> M) to
    `stop_time` every `step` (or over the communication `points`), or until omega changes sign
    after `stop_when_reversed_after` seconds, or until `stop_when(row)` is true for a row (a dict
    of the screen's values by name); with `derivatives`, each FMU's inputs are extrapolated with
    the other's output derivative. Returns a Record of time, M, the screen's outputs, measures
    and `extra` outputs and the drive's outputs (if an FMU), every `every` communication points."""
    points = grid(stop_time, step) if points is None else points
    cosimulation = Cosimulation(screen, drive, points, derivatives, every, extra, progress)
    return cosimulation.go(stop_when_reversed_after=stop_when_reversed_after, stop_when=stop_when)


class Reversal:
    """The stop at the vibrator's reversal: omega changes sign at or after `after` seconds (its
    sense taken at the first point from then on)."""

    def __init__(self, after):
        self.after, self.sense = after, 0.0

    def reached(self, t, omega):
        if t < self.after:
            return False
        if self.sense == 0.0:
            self.sense = np.sign(omega)
            return False
        return omega * self.sense <= 0.0


@dataclass
class Saved:
    """A co-simulation at a communication point: each FMU's state, and the master's own (where
    it stands in its schedule, the screen's outputs read there, how much of the record is
    written)."""

    states: list  # (Slave, FMU state)
    points: np.ndarray
    k: int
    values: list
    rows: int


class Cosimulation:
    """The loop of `run`, able to pause at a communication point, to be saved there whole and to
    go on from a saved point: with tunable parameters changed (`Slave.set`), and another
    schedule and other stop conditions from there on, so that runs which share a beginning
    (transients switched off at different times) run it once.

    At a point the master reads the screen, passes omega (and its rate) to the drive, reads the
    drive and records the row, then sets M and steps both: a pause comes before any of that, so
    what is set at a paused point (a tunable time) counts for it as if set from the start."""

    def __init__(self, screen, drive, points, derivatives=False, every=1, extra=(), progress=None):
        self.screen, self.drive, self.derivatives, self.every, self.progress = (
            screen,
            drive,
            derivatives,
            every,
            progress,
        )
        names = screen_outputs(screen.vr) + list(extra)
        self.names = names
        self.outputs, self.omega_port, self.m_port = screen.port(names), screen.port(["omega"]), screen.port(["M"])
        self.omega_index = names.index("omega")
        self.is_fmu = isinstance(drive, Slave)
        drive_names = [n for n in DRIVE_OUTPUTS if self.is_fmu and n in drive.vr]
        if self.is_fmu:
            self.drive_outputs, self.drive_omega = drive.port(drive_names), drive.port(["omega"])
            self.drive_m = drive.port(["M"])
        self.record = Record(["t", "M"] + names + [f"drive_{n}" for n in drive_names])
        self.points = np.asarray(points)
        self.k = 0
        self.values = self.outputs.get()

    def go(self, until=None, stop_when_reversed_after=None, stop_when=None, pause_when=None):
        """Steps on from the current point: to the point `until` (an index of the schedule), or
        to the first point at which `pause_when(t, omega)` is true, paused there before anything
        is done at it (returns None); or to the schedule's end or a stop condition of `run`
        (returns the Record)."""
        points, n_steps, values, record = self.points, len(self.points) - 1, self.values, self.record
        if until is not None and not self.k <= until <= n_steps:
            raise ValueError(f"point {until} is not ahead of point {self.k} in a schedule of {n_steps + 1}")
        reversal = None if stop_when_reversed_after is None else Reversal(stop_when_reversed_after)
        for k in range(self.k, n_steps + 1):
            t = float(points[k])
            omega = values[self.omega_index]
            if k == until or (pause_when is not None and k > self.k and pause_when(t, omega)):
                self.k, self.values = k, values
                return None
            moment_rate = 0.0
            if self.is_fmu:
                self.drive_omega.set([omega])
                if self.derivatives:
                    self.drive_omega.set_derivatives(self.omega_port.derivatives())
                drive_values = self.drive_outputs.get()
                moment = drive_values[0]
                if self.derivatives:
                    moment_rate = self.drive_m.derivatives()[0]
            else:
                drive_values = []
                moment = self.drive(t, omega)
            row = [t, moment] + values + drive_values
            if k % self.every == 0:
                record.rows.append(row)
            stopped = reversal is not None and reversal.reached(t, omega)
            if stopped or (stop_when is not None and stop_when(dict(zip(self.names, values)))):
                if k % self.every:
                    record.rows.append(row)
                break
            if k == n_steps:
                break
            self.m_port.set([moment])
            if self.derivatives:
                self.m_port.set_derivatives([moment_rate])
            h = float(points[k + 1]) - t
            self.screen.step(t, h)
            if self.is_fmu:
                self.drive.step(t, h)
            values = self.outputs.get()
            if self.progress is not None:
                self.progress(t + h)
        self.k, self.values = k, values
        return record

    def slaves(self):
        return [s for s in (self.screen, self.drive) if isinstance(s, Slave)]

    def save(self):
        """The whole co-simulation at the current point (its FMU states until `free`)."""
        states = [(s, s.fmu.getFMUstate()) for s in self.slaves()]
        return Saved(states, self.points, self.k, list(self.values), len(self.record.rows))

    def restore(self, saved):
        """Back at a saved point, with its schedule; the records returned since stay as they were."""
        for slave, state in saved.states:
            slave.fmu.setFMUstate(state)
        self.points, self.k, self.values = saved.points, saved.k, list(saved.values)
        self.record = Record(self.record.names, self.record.rows[: saved.rows])

    def free(self, saved):
        for slave, state in saved.states:
            slave.fmu.freeFMUstate(state)

    def reschedule(self, points):
        """Goes on from the current point over `points`, which must have the points so far."""
        points = np.asarray(points)
        if not np.array_equal(points[: self.k + 1], self.points[: self.k + 1]):
            raise ValueError(f"the new schedule differs from the one run so far (up to t = {self.points[self.k]} s)")
        self.points = points
