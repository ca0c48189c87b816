"""The checks of what a user gives before an FMU or a file sees it, each failing with a
`ScreenFmuError` of one line that names the field as given, the value and what is allowed: a
name among valid names (with the nearest one), a positive finite number, a start value against
the variable's declaration in the FMU's modelDescription (`start_value`)."""

import difflib
import math

from screen_fmu.errors import ScreenFmuError

SETTABLE = ("parameter", "input")


def nearest(name, valid):
    """' (did you mean X?)' for the valid name nearest to `name`, or '' when none is near."""
    close = difflib.get_close_matches(str(name), [str(v) for v in valid], n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def known(kind, name, valid):
    """`name` if it is one of `valid`; else the error naming it, the nearest valid name and all of them."""
    if name in valid:
        return name
    listed = ", ".join(map(str, valid))
    raise ScreenFmuError(f"unknown {kind} {name!r}{nearest(name, valid)}; valid: {listed}")


def all_known(what, names, valid, listed=True):
    """Every one of `names` among `valid`; else the error `what` 'name' with the nearest valid
    name (and, `listed`, all of them)."""
    for name in names:
        if name not in valid:
            every = f"; valid: {', '.join(map(str, valid))}" if listed else ""
            raise ScreenFmuError(f"{what} {name!r}{nearest(name, valid)}{every}")


def number(field, value, unit="", positive=False, at_least=None):
    """`value` as a finite float (above zero with `positive`, not below `at_least`); else the
    error naming `field` and the value."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ScreenFmuError(f"{field} = {value!r} is not a number") from None
    unit = f" {unit}" if unit else ""
    if not math.isfinite(x):
        raise ScreenFmuError(f"{field} = {value!r}{unit} must be a finite number")
    if positive and x <= 0.0:
        raise ScreenFmuError(f"{field} = {value!r}{unit} must be greater than 0{unit}")
    if at_least is not None and x < at_least:
        raise ScreenFmuError(f"{field} = {value!r}{unit} must be at least {at_least:g}{unit}")
    return x


def start_value(model, variable, name, value):
    """`value` checked against the modelDescription's `variable` of `model` (None: no such
    variable): settable, a number of its type and within its declared min and max. The FMU
    checks the rest itself (open bounds and bounds between parameters) and says so when it
    refuses."""
    if variable is None:
        return None
    if variable.causality not in SETTABLE:
        raise ScreenFmuError(f"{model}: {name} is an {variable.causality} of the FMU, not a value to set")
    kind = variable.type
    if kind == "Boolean":
        if not isinstance(value, bool | int):
            raise ScreenFmuError(f"{model}: {name} = {value!r} must be true or false")
        return bool(value)
    x = number(f"{model}: {name}", value)
    if kind in ("Integer", "Enumeration") and x != int(x):
        raise ScreenFmuError(f"{model}: {name} = {value!r} must be a whole number")
    low, high = (float(b) if b is not None else None for b in (variable.min, variable.max))
    if (low is not None and x < low) or (high is not None and x > high):
        bounds = f"[{'-inf' if low is None else f'{low:g}'}, {'inf' if high is None else f'{high:g}'}]"
        raise ScreenFmuError(f"{model}: {name} = {value!r} must lie in {bounds}")
    return int(x) if kind in ("Integer", "Enumeration") else x


def start_values(model, variables, values):
    """Every start value of `values` (by name) checked against the FMU's `variables` (by name):
    an unknown name is an error with the nearest settable name."""
    settable = [n for n, v in variables.items() if v.causality in SETTABLE]
    all_known(f"{model} has no variable", [n for n in values if n not in variables], settable, listed=False)
    return {name: start_value(model, variables[name], name, value) for name, value in values.items()}
