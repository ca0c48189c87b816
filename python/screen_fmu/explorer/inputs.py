"""The page's inputs of a case, grouped as `case.Case` is (the machine, the drive, the supply
program, the communication steps and the stop), and their reading into a `Case`: every value a
number within the FMU's bounds (its modelDescription's min and max) and the page's own (a mass,
a time, a step cannot be negative), or a message for its field and no case. Values are only ever
parsed as numbers or looked up among fixed choices."""

import math
from dataclasses import dataclass, replace

from screen_fmu import presets
from screen_fmu.case import DEFAULT, DRIVE_MODELS, SUPPLY, Drive, Steps, Supply
from screen_fmu.scenarios import scenario


@dataclass(frozen=True)
class Field:
    """A number of the case: `source` is the FMU it is a start value of ("screen", "motor"), or
    "case" (the steps and the stop, with the page's `unit`); `low` the page's lower bound
    (`above`: exclusive); `initial` the value the page starts with (None: empty, the FMU's start
    value); `required`: empty is refused."""

    name: str
    label: str
    source: str
    low: float | None = None
    above: bool = False
    initial: float | None = None
    required: bool = False
    unit: str = ""


STEPS = DEFAULT.steps
MACHINE = (
    Field("m_n", "unbalance m_n", "screen", 0.0, above=True),
    Field("feed_ratio", "feed / m_o", "screen", 0.0),
)
SUPPLY_FIELDS = (
    Field("t_on", "switch-on t_on", "motor", 0.0),
    Field("t_off", "switch-off t_off", "motor", 0.0),
    Field("t_ramp", "V/f ramp t_ramp", "motor", 0.0),
    Field("t_dc", "DC braking t_dc", "motor", 0.0),
    Field("U_dc", "DC voltage U_dc", "motor", 0.0),
)
RUN = (
    Field("step", "step", "case", 0.0, True, STEPS.step, True, "s"),
    Field("fine_step", "fine step (empty: none)", "case", 0.0, True, STEPS.fine_step, False, "s"),
    Field("fine_for", "fine for, after each switching", "case", 0.0, False, STEPS.fine_for, True, "s"),
    Field("stop", "stop at the latest", "case", 0.0, True, DEFAULT.stop, True, "s"),
)
NO_PRESET = "none"


def feed_fields(model):
    """The feed profile's shares of a screen FMU of another layout (none for the 4 × 4)."""
    return tuple(
        Field(name, f"share of column {name[len('feed_share') :]}", "screen", 0.0) for name in model.feed_shares()
    )


def groups(model):
    """The fields of a screen FMU's case by group, as the Case has them."""
    return {"machine": MACHINE + feed_fields(model), "supply": SUPPLY_FIELDS, "steps and stop": RUN}


def fields(model):
    return [f for group in groups(model).values() for f in group]


def declared(field, models):
    """The field's variable in the FMU it belongs to (None for the case's own)."""
    return models[field.source].variables.get(field.name) if field.source in models else None


def unit(field, models):
    """The field's unit as the page shows it (none for a ratio, the FMU's "1")."""
    v = declared(field, models)
    shown = v.unit if v is not None else field.unit
    return "" if shown == "1" else shown


def bounds(field, models):
    """The lowest and highest value (None: unbounded) and whether the lowest is excluded: the
    tighter of the FMU's declared bounds and the page's own."""
    v = declared(field, models)
    low, high, above = field.low, None, field.above
    if v is not None and v.low is not None and (low is None or v.low > low):
        low, above = v.low, False
    if v is not None:
        high = v.high
    return low, high, above


def check(field, text, models):
    """The value of a field's text (None: empty) and its message ("" when it is fine)."""
    text = "" if text is None else str(text).strip()
    if not text:
        return None, ("required" if field.required else "")
    try:
        value = float(text)
    except ValueError:
        return None, f"{text!r} is not a number"
    if not math.isfinite(value):
        return None, f"{text} is not a finite number"
    low, high, above = bounds(field, models)
    u = unit(field, models)
    if low is not None and (value <= low if above else value < low):
        return None, f"must be {'above' if above else 'at least'} {low:g} {u}".rstrip()
    if high is not None and value > high:
        return None, f"must be at most {high:g} {u}".rstrip()
    return value, ""


def read(texts, choices, model, motor):
    """The case of the page's texts by field name and its `choices` (drive, preset,
    derivatives), for the screen FMU `model` and the motor FMU `motor` (catalogue.Model), and
    the messages by field name (the case is None if there is one)."""
    models = {"screen": model, "motor": motor}
    values, messages = {}, {}
    for f in fields(model):
        values[f.name], message = check(f, texts.get(f.name), models)
        if message:
            messages[f.name] = message
    shares = feed_fields(model)
    if shares and not any(f.name in messages for f in shares):
        given = [values[f.name] if values[f.name] is not None else model.variables[f.name].start for f in shares]
        if None not in given and abs(sum(given) - 1.0) > 1e-6:
            messages[shares[-1].name] = f"the shares sum to {sum(given):g}: they must sum to 1"
    drive, preset = choices.get("drive"), choices.get("preset") or NO_PRESET
    if drive not in DRIVE_MODELS:
        messages["drive"] = f"one of {', '.join(DRIVE_MODELS)}"
    if preset != NO_PRESET and preset not in presets.codes():
        messages["preset"] = f"one of {', '.join(presets.codes())}"
    if messages:
        return None, messages
    fine = values["fine_step"]
    steps = Steps(values["step"], fine, values["fine_for"] if fine else 0.0, bool(choices.get("derivatives")))
    supply = Supply(**{k: values[k] for k in SUPPLY})
    case = replace(DEFAULT, drive=Drive(drive), supply=supply, steps=steps, stop=values["stop"])
    machine = {f.name: values[f.name] for f in groups(model)["machine"] if values[f.name] is not None}
    case = case.with_screen(machine)
    return (case if preset == NO_PRESET else scenario(preset, case)), {}


def initial_choices():
    return {"drive": DEFAULT.drive.model, "preset": NO_PRESET, "derivatives": STEPS.derivatives}
