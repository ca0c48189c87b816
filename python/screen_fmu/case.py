"""What a co-simulation of the pair runs: a `Case` of the machine (the screen's start values), the
drive (the motor's model and constants), the supply program and the communication steps.

A value left None is the FMU's own start value (`slave.start_values`): the default case,
`DEFAULT`, is the FMUs' defaults (11 kg, feed 0.2, supply off at 15 s, the double cage) with the
recommended communication steps (`Steps`). `schedule` is the one schedule of communication
points: finer from the start and from each switching instant of the supply program.
"""

import os
from dataclasses import dataclass, field, replace
from pathlib import Path

from screen_fmu import checks, master
from screen_fmu.errors import ScreenFmuError
from screen_fmu.paths import MOTOR_FMU, SCREEN_FMU
from screen_fmu.slave import start_values

# The motor FMU's drive_model values: the Kloss law, the single-cage and the double-cage dq model.
DRIVE_MODELS = {"kloss": 1, "dq": 2, "double-cage": 3}
# The motor's start values that make up the supply program.
SUPPLY = ("t_on", "t_off", "t_ramp", "t_dc", "U_dc")
# What a run may record: about ROW_BYTES a communication point (the master's row of some 40
# numbers as Python floats, and as the record's array), in half of the machine's memory.
ROW_BYTES = 1500
MEMORY = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
MAX_POINTS = MEMORY / 2 / ROW_BYTES


@dataclass(frozen=True)
class Steps:
    """The communication steps: `step` throughout, and `fine_step` for `fine_for` seconds from
    the start and from each switching instant of the supply (the dq model's electrical
    transients, 50 Hz at switch-on and off, the jolt of DC injection); each FMU's input
    extrapolated with the other's output derivative unless `derivatives` is False. The defaults
    are the recommended coupling (docs/coupling.md): within 0.4 % of the monolithic run."""

    step: float = 1e-2
    fine_step: float | None = 1e-3
    fine_for: float = 0.5
    derivatives: bool = True
    # The pair's own program: the fine step kept through a run-up that outlasts the fine window
    # (`pair.Pair`); the reproduction's cases keep their windows only (False).
    fine_run_up: bool = True
    # More instants from which the fine step holds for fine_for seconds (the reproduction's
    # steady window, sampled finely for the feed's flights).
    fine_from: tuple = ()

    def __post_init__(self):
        checks.number("step", self.step, "s", positive=True)
        if self.fine_step is not None:
            checks.number("fine_step", self.fine_step, "s", positive=True)
        checks.number("fine_for", self.fine_for, "s", at_least=0.0)

    @classmethod
    def fixed(cls, step, derivatives=True):
        """One step throughout."""
        return cls(step, None, 0.0, derivatives)

    def points(self, stop):
        """About how many communication points a run to `stop` has (an upper bound for up to
        four fine windows: the start, the switchings, `fine_from`)."""
        fine = 0.0 if self.fine_step is None else (4 + len(self.fine_from)) * self.fine_for / self.fine_step
        return stop / self.step + fine + 1


@dataclass(frozen=True)
class Machine:
    """The screen: the unbalance m_n (kg), the feed (mass / m_o) and other start values."""

    m_n: float | None = None
    feed: float | None = None
    parameters: dict = field(default_factory=dict)

    def __post_init__(self):
        for name, value in (("m_n", self.m_n), ("feed_ratio", self.feed)):
            if value is not None:
                checks.number(name, value)

    def values(self, t_since=None):
        """The screen's start values, its second maxima counting from `t_since` (if given)."""
        case = {"m_n": self.m_n, "feed_ratio": self.feed}
        since = {} if t_since is None else {"t_since": t_since}
        return {**{k: float(v) for k, v in case.items() if v is not None}, **since, **self.parameters}


@dataclass(frozen=True)
class Drive:
    """The motor: its drive model (a key of DRIVE_MODELS) and other start values."""

    model: str = "double-cage"
    parameters: dict = field(default_factory=dict)

    def __post_init__(self):
        checks.known("drive model", self.model, list(DRIVE_MODELS))


@dataclass(frozen=True)
class Supply:
    """The supply program (the motor's t_on, t_off, t_ramp, t_dc, U_dc; None: the FMU's)."""

    t_on: float | None = None
    t_off: float | None = None
    t_ramp: float | None = None
    t_dc: float | None = None
    U_dc: float | None = None

    def __post_init__(self):
        for k in SUPPLY:
            if getattr(self, k) is not None:
                checks.number(k, getattr(self, k), "V" if k == "U_dc" else "s")

    def values(self):
        return {k: getattr(self, k) for k in SUPPLY if getattr(self, k) is not None}


@dataclass(frozen=True)
class Case:
    """A co-simulation of the pair from rest: to the first reversal of omega after the supply's
    switch-off, or to `stop` (s)."""

    machine: Machine = Machine()
    drive: Drive = Drive()
    supply: Supply = Supply()
    steps: Steps = Steps()
    stop: float = 120.0
    # The screen FMU and the motor FMU: a path, or a model name packaged beside the default
    # ones (e.g. SuspendedScreen_8x4, a layout of scripts/build-fmus --layout 8x4).
    fmu: str | os.PathLike = "SuspendedScreen"
    motor_fmu: str | os.PathLike = "InductionMotor"

    def __post_init__(self):
        checks.number("stop", self.stop, "s", positive=True)
        if self.steps.step > self.stop:
            raise ScreenFmuError(f"step = {self.steps.step:g} s is longer than stop = {self.stop:g} s")
        record_fits(self.stop, self.steps.step, self.steps.points(self.stop))

    def screen_path(self):
        return fmu_path(self.fmu, SCREEN_FMU)

    def motor_path(self):
        return fmu_path(self.motor_fmu, MOTOR_FMU)

    def resolved(self, motor_defaults):
        """The case with the supply's switch-off time taken from the motor's start values
        where it leaves it to them (the screen's maxima since then need it)."""
        if self.supply.t_off is not None:
            return self
        return replace(self, supply=replace(self.supply, t_off=float(motor_defaults["t_off"])))

    @property
    def t_off(self):
        return self.supply.t_off

    def screen_values(self):
        return self.machine.values(self.t_off)

    def screen_parameters(self, screen_fmu=None):
        """Every screen parameter of the case: its start values over the FMU's defaults."""
        return {**start_values(screen_fmu or self.screen_path()), **self.screen_values()}

    def motor_values(self):
        return {"drive_model": DRIVE_MODELS[self.drive.model], **self.supply.values(), **self.drive.parameters}

    def with_motor(self, values):
        """The case with motor start values `values` by name: those of the supply program to
        the supply, `drive_model` to the drive, the rest to the drive's constants."""
        supply = replace(self.supply, **{k: float(v) for k, v in values.items() if k in SUPPLY})
        model = self.drive.model
        if "drive_model" in values:
            codes = {code: name for name, code in DRIVE_MODELS.items()}
            if values["drive_model"] not in codes:
                valid = ", ".join(f"{code} ({name})" for code, name in codes.items())
                raise ScreenFmuError(f"drive_model = {values['drive_model']!r} names no drive model: {valid}")
            model = codes[values["drive_model"]]
        constants = {k: v for k, v in values.items() if k not in SUPPLY and k != "drive_model"}
        drive = Drive(model, {**self.drive.parameters, **constants})
        return replace(self, supply=supply, drive=drive)

    def with_screen(self, values):
        """The case with screen start values `values` by name (m_n and feed_ratio to the machine)."""
        rest = {k: v for k, v in values.items() if k not in ("m_n", "feed_ratio")}
        machine = Machine(
            values.get("m_n", self.machine.m_n),
            values.get("feed_ratio", self.machine.feed),
            {**self.machine.parameters, **rest},
        )
        return replace(self, machine=machine)


def record_fits(stop, step, points):
    """Refuses a run to `stop` at `step` whose record of about `points` communication points
    would not fit in memory (`MAX_POINTS`), with the numbers."""
    if points > MAX_POINTS:
        need = points * ROW_BYTES / 2**30
        raise ScreenFmuError(
            f"stop = {stop:g} s at a step of {step:g} s is {points:.3g} communication points, "
            f"a record of about {need:.3g} GiB: at most {MAX_POINTS:.3g} points fit in half of this machine's "
            f"{MEMORY / 2**30:.0f} GiB (stop ≤ {MAX_POINTS * step:.3g} s at this step)"
        )


def fmu_path(fmu, default):
    """The path of an FMU given as a path or as a model name (`default`'s own name, or another
    packaged beside it, as scripts/build-fmus --layout CxL writes SuspendedScreen_CxL.fmu)."""
    if isinstance(fmu, str) and not fmu.endswith(".fmu") and os.sep not in fmu:
        path = default if fmu == default.stem else default.with_name(f"{fmu}.fmu")
    else:
        path = Path(fmu)
    if not path.is_file():
        raise ScreenFmuError(f"no FMU {str(fmu)!r}: {path} does not exist")
    return path


DEFAULT = Case()


def switching_instants(motor, motor_defaults):
    """When the supply program of the motor's start values `motor` (over `motor_defaults`)
    switches, s: on, off, and off the DC injection after the switch-off."""
    p = {**motor_defaults, **motor}
    return [p["t_on"], p["t_off"]] + ([p["t_off"] + p["t_dc"]] if p["t_dc"] > 0 else [])


def schedule(stop, steps, motor, motor_defaults, fine_from=()):
    """The communication points from 0 to `stop` of `steps` under the supply program of the
    motor's start values: every steps.step, and every steps.fine_step for steps.fine_for
    seconds from the start, from each switching instant and from each instant of steps.fine_from
    and of `fine_from`."""
    if steps.fine_step is None:
        return master.grid(stop, steps.step)
    instants = (0.0, *switching_instants(motor, motor_defaults), *steps.fine_from, *fine_from)
    return master.grid(stop, steps.step, steps.fine_step, instants, steps.fine_for)
