"""The case model's validation: each value a case cannot run is refused with one line that names
the field, the value and what is allowed; a case names its FMUs by path or by model name."""

import math
from dataclasses import replace
from pathlib import Path

import pytest

from screen_fmu import case as case_module
from screen_fmu.case import DEFAULT, Case, Drive, Machine, Steps, Supply, fmu_path, schedule
from screen_fmu.errors import ScreenFmuError


@pytest.mark.parametrize(
    ("make", "names"),
    [
        (lambda: Steps.fixed(0), ["step = 0 s", "greater than 0"]),
        (lambda: Steps.fixed(-0.01), ["step = -0.01 s", "greater than 0"]),
        (lambda: Steps(fine_step=0.0), ["fine_step = 0.0 s"]),
        (lambda: Steps(fine_for=-1.0), ["fine_for = -1.0 s", "at least 0"]),
        (lambda: Steps.fixed(math.nan), ["step = nan", "finite"]),
        (lambda: Case(stop=0.0), ["stop = 0.0 s", "greater than 0"]),
        (lambda: Case(stop=-1.0), ["stop = -1.0 s"]),
        (lambda: Case(stop="ten"), ["stop = 'ten'", "not a number"]),
        (lambda: Case(stop=0.001), ["step = 0.01 s is longer than stop = 0.001 s"]),
        (lambda: Drive("foo"), ["drive model 'foo'", "kloss, dq, double-cage"]),
        (lambda: Drive("klos"), ["'klos'", "did you mean 'kloss'?"]),
        (lambda: Supply(t_off=math.inf), ["t_off = inf s", "finite"]),
        (lambda: Machine(feed="heavy"), ["feed_ratio = 'heavy'", "not a number"]),
        (lambda: DEFAULT.with_motor({"drive_model": 7}), ["drive_model = 7", "1 (kloss), 2 (dq), 3 (double-cage)"]),
    ],
)
def test_a_value_a_case_cannot_run_is_refused_with_its_name_and_value(make, names):
    with pytest.raises(ScreenFmuError) as refused:
        make()
    assert isinstance(refused.value, ValueError)
    text = str(refused.value)
    assert "\n" not in text
    for name in names:
        assert name in text, text


def test_a_stop_too_long_for_memory_is_refused_with_the_numbers():
    with pytest.raises(ScreenFmuError) as refused:
        Case(stop=1e9)
    text = str(refused.value)
    points = 1e9 / DEFAULT.steps.step
    for part in ("stop = 1e+09 s", "step of 0.01 s", f"{points:.3g} communication points", "GiB", "stop ≤"):
        assert part in text, text
    limit = case_module.MAX_POINTS * DEFAULT.steps.step
    Case(stop=0.9 * limit)  # just below the bound: accepted
    with pytest.raises(ScreenFmuError):
        Case(stop=1.1 * limit)


def test_an_fmu_by_model_name_is_the_one_packaged_beside_the_default(tmp_path):
    default = tmp_path / "SuspendedScreen.fmu"
    layout = tmp_path / "SuspendedScreen_8x4.fmu"
    for path in (default, layout):
        path.write_bytes(b"")
    assert fmu_path("SuspendedScreen", default) == default
    assert fmu_path("SuspendedScreen_8x4", default) == layout
    assert fmu_path(str(layout), default) == layout
    assert fmu_path(Path(layout), default) == layout
    with pytest.raises(ScreenFmuError) as refused:
        fmu_path("SuspendedScreen_16x8", default)
    assert "SuspendedScreen_16x8" in str(refused.value) and "does not exist" in str(refused.value)


def test_the_motors_start_values_go_to_the_supply_and_the_drive():
    c = DEFAULT.with_motor({"t_off": 20, "drive_model": 1, "M_k": 60.0})
    assert c.supply.t_off == 20.0 and c.drive.model == "kloss" and c.drive.parameters == {"M_k": 60.0}
    assert c.motor_values() == {"drive_model": 1, "t_off": 20.0, "M_k": 60.0}
    s = DEFAULT.with_screen({"m_n": 20.0, "feed_ratio": 0.3, "beta": 0.25})
    assert (s.machine.m_n, s.machine.feed, s.machine.parameters) == (20.0, 0.3, {"beta": 0.25})
    assert s.screen_values() == {"m_n": 20.0, "feed_ratio": 0.3, "beta": 0.25}
    assert replace(s, supply=Supply(t_off=12.0)).screen_values()["t_since"] == 12.0


def test_the_schedule_is_fine_from_the_start_each_switching_and_the_steps_own_instants():
    motor = {"t_on": 0.0, "t_off": 3.0, "t_dc": 0.0}
    points = schedule(5.0, Steps(fine_from=(4.0,)), motor, motor)
    steps = dict(zip(points[:-1].round(6), points[1:] - points[:-1]))
    for t, h in ((0.0, 1e-3), (0.25, 1e-3), (1.0, 1e-2), (3.0, 1e-3), (3.6, 1e-2), (4.0, 1e-3), (4.6, 1e-2)):
        assert steps[t] == pytest.approx(h), t
    assert points[-1] == pytest.approx(5.0)
    coarse = schedule(5.0, replace(Steps(), fine_step=None), motor, motor)
    assert len(coarse) == 501
