"""What a co-simulation of the pair gave, as the FMUs measure it themselves (independently of the
communication step): the steady state over the 2 s before the switch-off, the start-up maxima
as read there, the coasting maxima and the motor's peaks at the end, the coasting time to rest.
A figure the run did not measure (a phase it did not reach, a machine not at rest by the stop)
is None, and the summary says what the run lacks for it."""

import math
from dataclasses import asdict, dataclass, field, fields

import numpy as np

from screen_fmu import measure

DIRECTIONS = ("x", "y", "alpha")
PHASES = ("start_up", "coasting")
# the maxima's names in `Summary.flat` (x_start_up … alpha_coasting)
MAXIMA = tuple(f"{q}_{phase}" for phase in PHASES for q in DIRECTIONS)
WINDOW = 2.0  # s: the screen's steady measures are over the last WINDOW seconds
RUN_UP = 0.95  # the run-up ends at this share of the synchronous speed


def row_at(record, t):
    """The index of the last row of `record` at or before `t` (within rounding)."""
    return int(np.nonzero(record.column("t") <= t + 1e-9)[0][-1])


@dataclass(frozen=True)
class Steady:
    """The screen's measures over the 2 s before a row, and the throw number k_p."""

    A_x: float
    A_y: float
    omega: float
    v_transport: float
    k_p: float

    @classmethod
    def at(cls, record, row, parameters):
        """At row `row` of `record`, with the screen's parameters by name (its g and beta)."""

        def read(name):
            return float(record.column(name)[row])

        a_y, omega = read("A_y"), read("omega_mean")
        k_p = measure.throw_number(a_y, omega, parameters)
        return cls(read("A_x"), a_y, omega, read("v_transport_mean"), k_p)


@dataclass(frozen=True)
class Maxima:
    """The largest deviations from rest |x − x0|, |y − y0| (m), |alpha − alpha0| (rad)."""

    x: float
    y: float
    alpha: float

    @classmethod
    def at(cls, record, row, since=False):
        """The maxima since the start (or, `since`, since the screen's t_since) read at `row`."""
        suffix = "_max_since" if since else "_max"
        return cls(*(float(record.column(q + suffix)[row]) for q in DIRECTIONS))


@dataclass(frozen=True)
class Summary:
    """The figures of one run, each only where the run measured it (None otherwise, with the
    reason in `missing`): the steady state over the WINDOW before the switch-off, the start-up
    maxima read there (or at the run's end if it stopped before), the coasting maxima since the
    switch-off, the coasting time from the switch-off to rest (the first reversal of omega),
    and the motor's peak moment and stator current (None without a motor FMU)."""

    t_off: float
    steady: Steady | None
    start_up: Maxima | None
    coasting: Maxima | None
    coasting_time: float | None
    M_peak: float | None = None
    I_peak: float | None = None
    end: float | None = None  # the run's last instant, s
    omega_end: float | None = None  # omega there, rad/s
    drive_model: str | None = None  # the motor's drive model (case.DRIVE_MODELS), if known
    missing: dict = field(default_factory=dict)  # figure: why the run did not measure it

    @classmethod
    def of(cls, record, t_off, parameters, drive_model=None, run_up=None):
        """The summary of `record` switched off at `t_off`, with the screen's parameters (and
        the drive model and the run-up's end, s, where known: a steady window that starts
        before it is not steady)."""
        t = record.column("t")
        end, omega, last = float(t[-1]), record.column("omega"), len(t) - 1
        missing = {}
        reached_off = end >= t_off - 1e-9
        at_off = row_at(record, t_off) if t[0] <= t_off + 1e-9 else 0
        at_off = at_off if reached_off else last
        started = bool(np.any(omega[: at_off + 1] != 0.0))
        steady = None
        if not started:
            missing["steady"] = f"the vibrator had not started by {t[at_off]:g} s"
        elif t_off < WINDOW - 1e-9:
            missing["steady"] = f"the supply is switched off at {t_off:g} s, before the first {WINDOW:g} s window ends"
        elif not reached_off:
            missing["steady"] = f"the run stops at {end:g} s, before the switch-off at {t_off:g} s"
        elif run_up is not None and not run_up <= t_off + 1e-9:
            when = f"ends at {run_up:.2f} s, after" if math.isfinite(run_up) else "has not ended by"
            missing["steady"] = (
                f"the run-up (to {100 * RUN_UP:g} % of the synchronous speed) {when} the switch-off at {t_off:g} s"
            )
        else:
            steady = Steady.at(record, at_off, parameters)
            if run_up is not None and run_up > t_off - WINDOW:
                missing["steady"] = f"the window holds the run-up's end at {run_up:.2f} s"
        start_up = Maxima.at(record, at_off) if started else None
        if not started:
            missing["start_up"] = f"the vibrator had not started by {t[at_off]:g} s"
        elif not reached_off:
            missing["start_up"] = f"to the stop at {end:g} s only, the supply still on"
        coasting, coasting_time = None, None
        if end <= t_off + 1e-9:
            missing["coasting"] = f"the run stops at {end:g} s, not after the switch-off at {t_off:g} s"
        elif not started:
            missing["coasting"] = f"the vibrator had not started by the switch-off at {t_off:g} s"
        else:
            coasting = Maxima.at(record, last, since=True)
            if omega[-1] * omega[at_off] <= 0.0:
                coasting_time = end - t_off
            else:
                missing["coasting_time"] = f"not at rest by the stop at {end:g} s, omega = {omega[-1]:.2f} rad/s"
        peaks = {}
        if "drive_M_peak" in record.names:
            peaks = {"M_peak": float(record.column("drive_M_peak")[-1])}
            peaks["I_peak"] = float(record.column("drive_I_s_peak")[-1])
        return cls(
            t_off,
            steady,
            start_up,
            coasting,
            coasting_time,
            **peaks,
            end=end,
            omega_end=float(omega[-1]),
            drive_model=drive_model,
            missing=missing,
        )

    def flat(self):
        """The figures by name: A_x … k_p, x_start_up … alpha_coasting, coasting_time, the peaks
        (None for a figure the run did not measure)."""
        steady = asdict(self.steady) if self.steady else dict.fromkeys(f.name for f in fields(Steady))
        out = dict(steady)
        for phase in PHASES:
            maxima = getattr(self, phase)
            out |= {f"{q}_{phase}": getattr(maxima, q) if maxima else None for q in DIRECTIONS}
        out["coasting_time"] = self.coasting_time
        return out | ({"M_peak": self.M_peak, "I_peak": self.I_peak} if self.M_peak is not None else {})

    def lines(self):
        """The summary as the main job prints it: a line per figure, or what the run lacks for it."""
        s, t_off, missing = self.steady, self.t_off, self.missing
        note = f"; {missing['steady']}" if "steady" in missing else ""
        window = f"steady ({t_off - WINDOW:g} s to {t_off:g} s{note})"
        if s is None:
            lines = [f"steady: not measured: {missing['steady']}"]
        else:
            lines = [
                f"{window}: A_x = {s.A_x:.5f} m  A_y = {s.A_y:.5f} m  "
                f"omega = {s.omega:.2f} rad/s  k_p = {s.k_p:.2f}  v_transport = {s.v_transport:.3f} m/s"
            ]
        for phase in PHASES:
            label = phase.replace("_", "-")
            m = getattr(self, phase)
            if m is None:
                lines.append(f"{label} maxima: none: {missing[phase]}")
            else:
                note = f" ({missing[phase]})" if phase in missing else ""
                lines.append(f"{label} maxima{note}: x = {m.x:.5f} m  y = {m.y:.5f} m  alpha = {m.alpha:.5f} rad")
        if self.coasting_time is not None:
            lines.append(f"coasting time: {self.coasting_time:.2f} s")
        elif "coasting_time" in missing:
            lines.append(f"coasting time: {missing['coasting_time']}")
        if self.M_peak is not None:
            kloss = self.drive_model == "kloss"
            current = "none (the Kloss law has no current)" if kloss else f"{self.I_peak:.1f} A"
            lines.append(f"peak motor moment: {self.M_peak:.1f} N.m  peak stator current: {current}")
        return lines

    def __str__(self):
        return "\n".join(self.lines())
