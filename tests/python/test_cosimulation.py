"""Co-simulation on the master (screen_fmu.master): the motor FMU's Kloss law closed on the screen
FMU's speed reaches the model core's steady state; an FMU state serialized in one process
continues in another."""

import json
import subprocess
import sys

import numpy as np

from fmus import DATA
from screen_fmu import master
from screen_fmu.case import DRIVE_MODELS
from screen_fmu.slave import Slave

H = 1e-3


def reference():
    """The model core's steady state (kept equal to the core by tests/steady_reference.rs)."""
    rows = (DATA / "steady_core.csv").read_text().splitlines()[1:]
    return {q: float(v) for q, v in (row.split(",") for row in rows)}


def test_the_kloss_loop_reaches_the_cores_steady_state(fmu_path, motor_path):
    screen = Slave(fmu_path, "screen")
    motor = Slave(motor_path, "kloss", {"drive_model": DRIVE_MODELS["kloss"], "t_off": 1e6})
    try:
        record = master.run(screen, motor, 12.0, H)
    finally:
        screen.close()
        motor.close()
    core = reference()
    # the screen's own measures over the last 2 s
    assert abs(record.column("omega_mean")[-1] - core["omega"]) <= 0.01 * abs(core["omega"])
    assert abs(record.column("A_x")[-1] - core["A_x"]) <= 0.03 * core["A_x"]
    assert abs(record.column("A_y")[-1] - core["A_y"]) <= 0.03 * core["A_y"]


# Run in tests/python, so that the child imports this module's `run`.
CONTINUE = """
import json
from screen_fmu.slave import Slave
from test_cosimulation import run
slave = Slave({fmu!r}, "child")
run(slave, 0.0, 100)
state = slave.fmu.getFMUstate()
open({state_file!r}, "wb").write(bytes(slave.fmu.serializeFMUstate(state)))
print(json.dumps(run(slave, 0.1, 100)))
"""


def run(slave, t0, steps):
    """Steps of H with a constant moment from t0; the rows after each step."""
    points = t0 + H * np.arange(steps + 1)
    record = master.run(slave, lambda t, omega: -20.0, points[-1], H, points=points)
    return record.rows[1:]


def test_a_state_serialized_in_one_process_continues_in_another(fmu_path, tmp_path):
    state_file = tmp_path / "state.bin"
    code = CONTINUE.format(fmu=fmu_path, state_file=str(state_file))
    child = subprocess.run([sys.executable, "-c", code], cwd=DATA.parent, capture_output=True, text=True, check=True)
    expected = json.loads(child.stdout)
    slave = Slave(fmu_path, "parent")
    slave.fmu.setFMUstate(slave.fmu.deSerializeFMUstate(state_file.read_bytes()))
    continued = run(slave, 0.1, 100)
    assert continued == expected, "bit-identical continuation"
    assert continued[0] != continued[-1], "the machine moves"
