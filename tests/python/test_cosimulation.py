"""Co-simulation loops in fmpy: the Kloss drive closed on the FMU's speed reaches the model
core's steady state; an FMU state serialized in one process continues in another."""

import json
import subprocess
import sys

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from screen import amplitude_per_revolution, kloss, reference

H = 1e-3


def instantiate(fmu_path, name):
    md = read_model_description(fmu_path)
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=extract(fmu_path),
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=name,
    )
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return slave, vr


def test_the_kloss_loop_reaches_the_cores_steady_state(fmu_path):
    slave, vr = instantiate(fmu_path, "kloss")
    observed = [vr[n] for n in ("omega", "phi", "x", "y")]
    end, window = 12.0, 2.0
    steps = round(end / H)
    rows = []
    omega = slave.getReal([vr["omega"]])[0]
    for n in range(steps):
        slave.setReal([vr["M"]], [kloss(omega)])
        slave.doStep(currentCommunicationPoint=n * H, communicationStepSize=H)
        values = slave.getReal(observed)
        omega = values[0]
        if (n + 1) * H >= end - window - 1e-9:
            rows.append([(n + 1) * H] + values)
    slave.terminate()
    slave.freeInstance()
    t, omega, phi, x, y = np.array(rows).T
    core = reference()
    assert abs(omega.mean() - core["omega"]) <= 0.01 * abs(core["omega"])
    assert abs(amplitude_per_revolution(t, phi, x) - core["A_x"]) <= 0.03 * core["A_x"]
    assert abs(amplitude_per_revolution(t, phi, y) - core["A_y"]) <= 0.03 * core["A_y"]


CONTINUE = """
import json
import sys
sys.path.insert(0, {tests!r})
from test_cosimulation import instantiate, run
slave, vr = instantiate({fmu!r}, "child")
run(slave, vr, 0.0, 100)
state = slave.getFMUstate()
open({state_file!r}, "wb").write(bytes(slave.serializeFMUstate(state)))
print(json.dumps(run(slave, vr, 0.1, 100)))
"""


def run(slave, vr, t0, steps):
    """Steps of H with a constant moment; the outputs after each step."""
    outputs = [v for n, v in vr.items() if n in ("x", "y", "alpha", "phi", "omega", "S1", "S2", "P")]
    slave.setReal([vr["M"]], [-20.0])
    rows = []
    for n in range(steps):
        slave.doStep(currentCommunicationPoint=t0 + n * H, communicationStepSize=H)
        rows.append(slave.getReal(outputs))
    return rows


def test_a_state_serialized_in_one_process_continues_in_another(fmu_path, tmp_path):
    from conftest import ROOT

    state_file = tmp_path / "state.bin"
    code = CONTINUE.format(tests=str(ROOT / "tests" / "python"), fmu=fmu_path, state_file=str(state_file))
    child = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    expected = json.loads(child.stdout)
    slave, vr = instantiate(fmu_path, "parent")
    state = slave.deSerializeFMUstate(state_file.read_bytes())
    slave.setFMUstate(state)
    continued = run(slave, vr, 0.1, 100)
    assert continued == expected, "bit-identical continuation"
    assert continued[0] != continued[-1], "the machine moves"
