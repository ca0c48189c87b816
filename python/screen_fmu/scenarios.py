"""The main job's scenarios as cases (`case.Case`) over the options' case: by name (default,
soft-start, braked-stop), the paper's ten cases paper-<m_n>-<feed>, a preset of
data/presets.csv by its name (the screen's preset with the Kloss drive and the preset's drive
constants), or a JSON file {"screen": {start values}, "motor": {start values}, "stop": seconds}
whose values override the options; "fmu" (and "motor_fmu") names another FMU, e.g. a layout's
SuspendedScreen_8x4."""

import json
import os
from dataclasses import replace
from pathlib import Path

from fmpy import read_model_description

from screen_fmu import checks, paper, presets
from screen_fmu.case import DEFAULT, DRIVE_MODELS
from screen_fmu.errors import ScreenFmuError

# What each named scenario changes in the motor's start values.
NAMED = {"default": {}, "soft-start": {"t_ramp": 4.0}, "braked-stop": {"t_dc": 10.0, "U_dc": 40.0}}
PAPER_CASES = [(m_n, feed) for m_n in paper.UNBALANCES for feed in paper.FEEDS]
# The keys of a scenario file: start values of each FMU, the stop time, the FMUs (`case.Case`).
FILE_KEYS = ("screen", "motor", "stop", "fmu", "motor_fmu")


def variable_names(path):
    """The variable names of the FMU at `path` (a missing FMU: the error that says so)."""
    if not Path(path).is_file():
        raise ScreenFmuError(f"{path}: no such FMU file")
    return [v.name for v in read_model_description(str(path)).modelVariables]


def paper_name(m_n, feed):
    return f"paper-{m_n:g}-{feed:g}"


def names():
    """Every scenario name (the paper's cases by theirs), for messages."""
    return [*NAMED, *presets.codes(), "paper-<m_n>-<feed>"]


def scenario(name, case=DEFAULT, variables=None):
    """The case of scenario `name` (a name or a JSON file) over `case`; a ScreenFmuError if
    unknown, missing or malformed. `variables`: the (screen, motor) variable names a file's
    values are checked against (default: those of the case's FMUs)."""
    if name.startswith("paper-"):
        return paper_scenario(name, case)
    if name in NAMED:
        return case.with_motor(NAMED[name])
    codes = presets.codes()
    if name in codes:
        motor = {"drive_model": DRIVE_MODELS["kloss"], **presets.mod_of(name)["drive"]}
        return case.with_screen({"preset": codes[name]}).with_motor(motor)
    path = Path(name)
    if path.is_file():
        return scenario_file(path, case, variables)
    if path.suffix == ".json" or os.sep in name:
        raise ScreenFmuError(f"scenario file {name} does not exist")
    raise ScreenFmuError(
        f"unknown scenario {name!r}{checks.nearest(name, names())}: {', '.join(names())} or a JSON file"
    )


def paper_scenario(name, case):
    try:
        m_n, feed = (float(v) for v in name[len("paper-") :].split("-"))
    except ValueError:
        m_n = feed = None
    if (m_n, feed) not in PAPER_CASES:
        listed = ", ".join(paper_name(*c) for c in PAPER_CASES)
        raise ScreenFmuError(f"scenario {name!r} is not one of the paper's cases: {listed}")
    return case.with_screen({"m_n": m_n, "feed_ratio": feed})


def scenario_file(path, case, variables=None):
    """The case of the JSON scenario file at `path` over `case`: every key and variable name
    checked (an error names the file, the key and the nearest valid one)."""
    try:
        given = json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise ScreenFmuError(f"{path}: not valid JSON: {e.msg} at line {e.lineno}, column {e.colno}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ScreenFmuError(f"{path}: cannot be read: {e}") from None
    if not isinstance(given, dict):
        raise ScreenFmuError(f"{path}: a scenario is a JSON object with the keys {', '.join(FILE_KEYS)}")
    checks.all_known(f"{path}: unknown key", given, FILE_KEYS)
    fmus = {k: given[k] for k in ("fmu", "motor_fmu") if k in given}
    case = replace(case, **fmus)
    screen, motor = variables or (variable_names(case.screen_path()), variable_names(case.motor_path()))
    parts = {}
    for part, valid in (("screen", screen), ("motor", motor)):
        values = given.get(part, {})
        if not isinstance(values, dict):
            raise ScreenFmuError(f"{path}: {part!r} must be an object of start values by variable name")
        checks.all_known(f"{path}: {part}: unknown variable", values, valid, listed=False)
        parts[part] = values
    case = case.with_screen(parts["screen"]).with_motor(parts["motor"])
    stop = checks.number(f"{path}: stop", given["stop"], "s", positive=True) if "stop" in given else case.stop
    return replace(case, stop=stop)
