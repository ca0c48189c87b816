"""One case's co-simulation on a Dask worker: a spec of the reproduction made a `case.Case` (the
SuspendedScreen FMU with the InductionMotor FMU's Kloss law, drive_model 1, in the loop), run as
`pair.Pair` runs every case, each input extrapolated with the other FMU's output derivative
(d omega/dt, dM/dt), on the reproduction's own step program `STEPS`: the main job's
communication steps (`case.Steps`, on `case.schedule`) with the fine windows only, not the
pair's fine run-up.
The figures are the screen's own measures, sampled inside the FMU from its dense output whatever
the step. Nothing here touches the report: a case returns plain numbers (and short traces)."""

import hashlib
import os
import tempfile
from dataclasses import replace

from screen_fmu import paper
from screen_fmu.case import DRIVE_MODELS, Case, Steps
from screen_fmu.pair import open_pair
from screen_fmu.slave import start_values

STEPS = Steps(fine_run_up=False)

_FMU_FILES = {}


def fmu_file(fmu):
    """A path to the FMU: `fmu` is a path, or the FMU's bytes (a remote cluster gets those)."""
    if isinstance(fmu, str | os.PathLike):
        return str(fmu)
    key = hashlib.sha256(fmu).hexdigest()
    if key not in _FMU_FILES or not os.path.exists(_FMU_FILES[key]):
        fd, path = tempfile.mkstemp(suffix=".fmu", prefix="repro-")
        with os.fdopen(fd, "wb") as f:
            f.write(fmu)
        _FMU_FILES[key] = path
    return _FMU_FILES[key]


def screen_values(spec, screen):
    """Screen start values of a spec: the paper's case and any overridden parameters (factors
    on the screen's start values `screen`)."""
    start = paper.screen_start(spec.m_n, spec.feed)
    start.update(spec.part("params"))
    for name, factor in spec.part("scale").items():
        start[name] = start.get(name, screen[name]) * factor
    return start


def drive_values(spec, motor, t_off):
    """Motor start values of a spec: the Kloss drive switched off at `t_off`, factors on the
    drive's start values `motor` ("drive_scale") and overridden values ("drive", e.g. its
    switch-on t_on)."""
    scaled = {name: motor[name] * f for name, f in spec.part("drive_scale").items()}
    return {"drive_model": DRIVE_MODELS["kloss"], "t_off": t_off, **scaled, **spec.part("drive")}


def case_of(spec, defaults, stop, t_off=None, fine_from=()):
    """The `Case` of a spec with the FMUs' start values `defaults` (screen, motor): run to
    `stop`, the supply off at `t_off` (default: at the stop, from when the screen's
    `*_max_since` count), the fine step also from the instants `fine_from`; on the packaged FMUs
    until a worker gives it its own files."""
    screen, motor = defaults
    t_off = stop if t_off is None else t_off
    case = Case(steps=replace(STEPS, fine_from=tuple(fine_from)), stop=stop)
    return case.with_screen(screen_values(spec, screen)).with_motor(drive_values(spec, motor, t_off))


def drive_sense(case):
    """The sense of a case's drive (its own, or the motor FMU's default)."""
    return float(case.drive.parameters.get("sense", start_values(case.motor_path())["sense"]))


def cosimulate(case, extra=()):
    """A case's co-simulation from rest to its stop (as `pair.Pair` runs it, with the outputs
    `extra` recorded too): its Record."""
    with open_pair(case) as pair:
        return pair.run(extra=extra)
