"""Start values checked against a modelDescription's declarations before an FMU sees them, on
synthetic variables: the nearest name for a misspelt one, the declared range for a number."""

from types import SimpleNamespace

import pytest

from screen_fmu import checks
from screen_fmu.errors import ScreenFmuError


def variable(causality="parameter", kind="Real", low=None, high=None):
    return SimpleNamespace(causality=causality, type=kind, min=low, max=high)


VARIABLES = {
    "feed_ratio": variable(),
    "t_since": variable(low="0"),
    "drive_model": variable(kind="Integer", low="1", high="3"),
    "integrator": variable(kind="Enumeration"),
    "A_x": variable(causality="output"),
}


@pytest.mark.parametrize(
    ("values", "text"),
    [
        ({"feedratio": 0.1}, "Screen has no variable 'feedratio' (did you mean 'feed_ratio'?)"),
        ({"t_since": -5}, "Screen: t_since = -5 must lie in [0, inf]"),
        ({"drive_model": 4}, "Screen: drive_model = 4 must lie in [1, 3]"),
        ({"drive_model": 1.5}, "Screen: drive_model = 1.5 must be a whole number"),
        ({"A_x": 1.0}, "Screen: A_x is an output of the FMU, not a value to set"),
        ({"feed_ratio": "a lot"}, "Screen: feed_ratio = 'a lot' is not a number"),
    ],
)
def test_a_value_the_declaration_refuses_is_named_with_what_is_allowed(values, text):
    with pytest.raises(ScreenFmuError) as refused:
        checks.start_values("Screen", VARIABLES, values)
    assert str(refused.value) == text


def test_values_within_the_declarations_pass_with_their_types():
    checked = checks.start_values("Screen", VARIABLES, {"feed_ratio": 1, "drive_model": 2.0, "integrator": 1})
    assert checked == {"feed_ratio": 1.0, "drive_model": 2, "integrator": 1}
    assert isinstance(checked["drive_model"], int)


def test_the_nearest_name_only_when_one_is_near():
    assert checks.nearest("feedratio", VARIABLES) == " (did you mean 'feed_ratio'?)"
    assert checks.nearest("zzz", VARIABLES) == ""
