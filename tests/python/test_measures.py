"""The screen's running measures, read through fmpy, are the measures of screen_fmu.measure
(docs/model.md, "Measurements") taken from the same run sampled every
0.5 ms: the amplitudes per revolution and the mean speed and transport velocity over the last
2 s, and the maxima of the deviations from rest since the start and since t_since."""

import numpy as np
import pytest

from screen_fmu import master, measure
from screen_fmu.case import DRIVE_MODELS
from screen_fmu.layout import Layout
from screen_fmu.slave import Slave

STOP, T_SINCE, STEP = 6.0, 4.0, 5e-4


@pytest.fixture(scope="module")
def record(fmu_path, motor_path):
    screen = Slave(fmu_path, "screen", {"t_since": T_SINCE})
    motor = Slave(motor_path, "motor", {"drive_model": DRIVE_MODELS["kloss"], "t_off": 2 * STOP})
    try:
        return master.run(screen, motor, STOP, STEP)
    finally:
        screen.close()
        motor.close()


def test_the_window_measures_are_those_of_the_sampled_run(record):
    sampled = measure.steady(record, 2.0)
    # The layers' mean displacement, as the FMU takes it.
    t = record.column("t")
    feed = np.mean([record.column(name) for name in Layout.of(record.names).layer_positions()], axis=0)
    window = t >= STOP - 2.0 - 1e-9
    v = (feed[window][-1] - feed[window][0]) / 2.0
    phi = record.column("phi")[window]
    omega = (phi[-1] - phi[0]) / 2.0
    for name, expected in (
        ("A_x", sampled["A_x"]),
        ("A_y", sampled["A_y"]),
        ("omega_mean", omega),
        ("omega_mean", sampled["omega"]),
        ("v_transport_mean", v),
    ):
        assert record.column(name)[-1] == pytest.approx(expected, rel=5e-3), name


def test_the_maxima_are_those_of_the_sampled_run(record):
    t = record.column("t")
    for q in ("x", "y", "alpha"):
        deviation = np.abs(record.column(q) - record.column(q)[0])
        assert record.column(f"{q}_max")[-1] == pytest.approx(deviation.max(), rel=5e-3), q
        assert record.column(f"{q}_max_since")[-1] == pytest.approx(deviation[t >= T_SINCE].max(), rel=5e-3), q
    assert record.column("y_max")[-1] > record.column("y_max_since")[-1], "the start-up's resonance is larger"
