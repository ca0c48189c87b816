"""The summary of a run says only what the run measured: on synthetic records of whole runs,
of runs cut short before or after the switch-off, and of machines that never started."""

import math

import pytest

from records import PARAMETERS, run
from screen_fmu.summary import Summary


def summary(record, t_off, drive_model="double-cage", run_up=1.0):
    return Summary.of(record, t_off, PARAMETERS, drive_model, run_up)


def test_a_whole_run_gives_every_figure():
    s = summary(run(60.0, 15.0, rest=40.0), 15.0)
    assert s.missing == {}
    assert s.steady.A_x == pytest.approx(4e-3) and s.steady.A_y == pytest.approx(3e-3)
    assert s.start_up.x == pytest.approx(15e-3)  # read at the switch-off
    assert s.coasting.x == pytest.approx(25e-3)  # since the switch-off, at the end
    assert s.coasting_time == pytest.approx(25.0)
    text = str(s)
    assert text.splitlines()[0].startswith("steady (13 s to 15 s): A_x = 0.00400 m")
    assert "coasting time: 25.00 s" in text
    assert "peak stator current: 10.0 A" in text


def test_a_run_stopped_before_the_switch_off_has_no_steady_window_and_no_coasting():
    s = summary(run(10.0, 15.0), 15.0)
    assert s.steady is None and s.coasting is None and s.coasting_time is None
    lines = str(s).splitlines()
    assert lines[0] == "steady: not measured: the run stops at 10 s, before the switch-off at 15 s"
    assert lines[1].startswith("start-up maxima (to the stop at 10 s only, the supply still on): x = 0.01000 m")
    assert lines[2] == "coasting maxima: none: the run stops at 10 s, not after the switch-off at 15 s"
    assert not any(line.startswith("coasting time") for line in lines), "no coasting time, least of all a negative one"
    assert s.flat()["A_x"] is None and s.flat()["coasting_time"] is None


def test_a_switch_off_after_the_stop_is_named_with_both_times():
    text = str(summary(run(120.0, 200.0), 200.0))
    assert "the run stops at 120 s, before the switch-off at 200 s" in text
    assert "198 s" not in text and "-80" not in text


def test_a_machine_still_turning_at_the_stop_has_no_coasting_time():
    s = summary(run(30.0, 15.0), 15.0)
    assert s.coasting is not None, "the coasting happened: its maxima so far"
    assert s.coasting_time is None
    omega = s.omega_end
    assert f"coasting time: not at rest by the stop at 30 s, omega = {omega:.2f} rad/s" in str(s)
    assert abs(omega) > 1.0


def test_a_switch_off_at_the_start_measures_nothing():
    s = summary(run(20.0, 0.0, run_up=1.0), 0.0)
    assert s.steady is None and s.start_up is None and s.coasting is None and s.coasting_time is None
    text = str(s)
    assert "-2 s" not in text and "0.00000" not in text, text
    assert "the vibrator had not started by 0 s" in text


def test_a_switch_off_before_the_first_window_ends():
    s = summary(run(20.0, 1.5, run_up=0.5, rest=10.0), 1.5)
    assert s.steady is None
    assert "the supply is switched off at 1.5 s, before the first 2 s window ends" in str(s)


def test_a_switch_off_before_the_run_up_ends():
    s = summary(run(30.0, 5.0, run_up=8.0, rest=20.0), 5.0, run_up=float("nan"))
    assert s.steady is None
    assert "the run-up (to 95 % of the synchronous speed) has not ended by the switch-off at 5 s" in str(s)
    late = summary(run(30.0, 5.0, run_up=8.0, rest=20.0), 5.0, run_up=6.5)
    assert "ends at 6.50 s, after the switch-off at 5 s" in late.missing["steady"]


def test_a_window_that_holds_the_run_ups_end_says_so():
    s = summary(run(20.0, 2.0, run_up=1.0, rest=10.0), 2.0, run_up=1.2)
    assert s.steady is not None
    assert str(s).splitlines()[0].startswith("steady (0 s to 2 s; the window holds the run-up's end at 1.20 s): A_x")


@pytest.mark.parametrize("model", ["kloss", "double-cage"])
def test_the_kloss_law_alone_has_no_current(model):
    s = summary(run(60.0, 15.0, rest=40.0, current=0.0), 15.0, drive_model=model)
    line = next(line for line in str(s).splitlines() if line.startswith("peak motor moment"))
    if model == "kloss":
        assert line.endswith("peak stator current: none (the Kloss law has no current)")
    else:
        assert line.endswith("peak stator current: 0.0 A"), "a dq motor's current is measured, even if zero"


def test_the_throw_number_is_that_of_the_steady_amplitude():
    s = summary(run(60.0, 15.0, rest=40.0), 15.0)
    expected = 3e-3 * 100.0**2 / (PARAMETERS["g"] * math.cos(PARAMETERS["beta"]))
    assert s.steady.k_p == pytest.approx(expected)
