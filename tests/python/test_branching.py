"""The resumable master (master.Cosimulation): a co-simulation saved at a communication point
and switched off there (the tunable t_off and t_since) gives bit for bit the run that had that
switch-off from the start, and, taken back, goes on as if the branch had never run."""

import numpy as np
import pytest

from screen_fmu import master
from screen_fmu.case import DRIVE_MODELS
from screen_fmu.slave import Slave

STOP, EARLY, LATE = 2.5, 1.0, 1.5


def schedule(t_off):
    return master.grid(STOP, 1e-2, 1e-3, (0.0, t_off), 0.5)


def slaves(fmu_path, motor_path, t_off):
    screen = Slave(fmu_path, "screen", {"t_since": t_off})
    motor = Slave(motor_path, "motor", {"drive_model": DRIVE_MODELS["kloss"], "t_off": t_off})
    return screen, motor


def alone(fmu_path, motor_path, t_off):
    """The run with its switch-off from the start."""
    screen, motor = slaves(fmu_path, motor_path, t_off)
    try:
        return master.run(screen, motor, STOP, 1e-2, derivatives=True, points=schedule(t_off)).rows
    finally:
        screen.close()
        motor.close()


def test_a_branch_from_a_saved_point_is_the_run_switched_off_there(fmu_path, motor_path):
    screen, motor = slaves(fmu_path, motor_path, LATE)
    try:
        run = master.Cosimulation(screen, motor, schedule(LATE), derivatives=True)
        run.go(until=int(np.searchsorted(run.points, EARLY)) - 1)
        saved = run.save()
        with pytest.raises(ValueError, match="differs from the one run so far"):
            run.reschedule(master.grid(STOP, 1e-2))
        run.reschedule(schedule(EARLY))
        screen.set("t_since", EARLY)
        motor.set("t_off", EARLY)
        early = run.go()
        run.restore(saved)
        run.free(saved)
        late = run.go()
    finally:
        screen.close()
        motor.close()
    assert early.rows == alone(fmu_path, motor_path, EARLY)
    assert late.rows == alone(fmu_path, motor_path, LATE)
    t, moment = early.column("t"), early.column("M")
    assert np.all(moment[t >= EARLY] == 0.0) and np.all(moment[t < EARLY] != 0.0), "off at the branch's time"
    assert early.rows[: len(late.rows)] != late.rows, "the branches differ"
