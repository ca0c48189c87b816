"""A case run through the pair (screen_fmu.pair): the fine step after the switch-on lasts through
the run-up, to 95 % of the synchronous speed, when that takes longer than the fine window; a
run-up within the window leaves the schedule as it is; the loop's wall time holds the time of
each FMU's steps."""

from dataclasses import replace

import numpy as np

from screen_fmu import DEFAULT, Drive, Supply, open_pair
from screen_fmu.pair import run_up_end

T_OFF, STOP = 3.0, 4.0


def run(case):
    with open_pair(replace(case, supply=Supply(t_off=T_OFF), stop=STOP)) as pair:
        record = pair.run()
        return record, pair.points(), run_up_end(record, pair.motor_parameters)


def test_a_slow_run_up_is_sampled_at_the_fine_step_to_its_end():
    # the Kloss drive runs the heavy machine up in about 1 s, past the 0.5-s fine window
    case = DEFAULT.with_screen({"m_n": 20.0, "feed_ratio": 0.4})
    record, _, end = run(replace(case, drive=Drive("kloss")))
    steps = case.steps
    assert end > steps.fine_for
    t = record.column("t")
    h = np.diff(t)
    assert np.allclose(h[t[:-1] < end - 1e-9], steps.fine_step), "fine through the run-up"
    # then the coarse step, stretched (as every segment of the schedule) to end at the switch-off
    coarse = h[(t[:-1] > end + steps.step) & (t[1:] < T_OFF - 1e-9)]
    assert len(coarse) > 100 and np.allclose(coarse, steps.step, rtol=0.01), "then the coarse step"
    assert np.any(np.isclose(t, T_OFF, rtol=0, atol=1e-9)), "a point at the switch-off"


def test_a_run_up_within_the_fine_window_keeps_the_schedule():
    record, points, end = run(DEFAULT)
    assert end < DEFAULT.steps.fine_for
    assert np.array_equal(record.column("t"), points[: len(record.rows)])


def test_the_loop_time_holds_each_fmus_steps():
    with open_pair(replace(DEFAULT, supply=Supply(t_off=T_OFF), stop=STOP)) as pair:
        pair.run()
        screen, motor = pair.stepping
        assert screen > 0.0 and motor > 0.0
        assert screen + motor < pair.wall, "the loop's wall time holds both FMUs' fmi2DoStep"
