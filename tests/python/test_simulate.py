"""`fmpy simulate` of each packaged FMU's default experiment, driven by the input file the FMU
carries (documentation/<model>_in.csv: the screen by a start-up moment, the motor by an omega
profile), against the reviewed reference result it carries (documentation/<model>_ref.csv, the
same bytes as docs/fmu/<model>_ref.csv): the command any user of fmpy runs to check an FMU
against its reference, run here as such.

A reference was written by
    fmpy simulate target/fmu/<model>.fmu --input-file docs/fmu/<model>_in.csv \
        --output-file docs/fmu/<model>_ref.csv
and is replaced the same way when a change of the model is meant to change the result.
"""

import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy.util import read_csv

from fmus import built
from screen_fmu import slave
from screen_fmu.master import SCREEN_MEASURES
from screen_fmu.paths import ROOT

# Per column: the largest difference accepted (SI units). About 1 % of each quantity's swing
# in steady operation, and of the energies over the run; the feed's columns and layers those
# of the FMU's layout (`screen_tolerances`).
SCREEN = {
    "x": 3e-5,
    "y": 3e-5,
    "alpha": 3e-5,
    "phi": 1e-2,
    "omega": 1e-1,
    "x_dot": 3e-3,
    "y_dot": 3e-3,
    "alpha_dot": 3e-3,
    "S1": 30.0,
    "S2": 30.0,
    "P": 10.0,
    "F_sieve": 80.0,
    "v_transport": 5e-3,
    "E_mech": 1.0,
    "W_drive": 1.0,
    "D_bearing": 1.0,
    "D_rope": 1.0,
    "D_impact": 1.0,
    "D_friction": 1.0,
    # The running measures: amplitudes and maxima as the displacements, means as their quantities.
    **{q: 3e-5 for q in SCREEN_MEASURES if not q.endswith("_mean")},
    "omega_mean": 1e-1,
    "v_transport_mean": 5e-3,
}
# The motor through its run-up, steady running and switch-off: about 1 % of the swing of each
# (the moment's 140 N·m at switch-on, the current's 38 A, the power's 12 kW).
MOTOR = {"M": 1.0, "I_s": 0.3, "P_el": 100.0, "M_peak": 1.0, "I_s_peak": 0.3}


def screen_tolerances(path):
    """SCREEN with the layers' positions and the feed elements and sieve points of the FMU's
    layout: the feed elements fly a few millimetres above the sieve."""
    layout = slave.layout(path)
    feed = {name: 1e-3 for name in layout.layer_positions()} | {name: 1e-4 for name in layout.elements()}
    return SCREEN | feed | {name: 3e-5 for name in layout.sieve()}


TOLERANCES = {"SuspendedScreen": screen_tolerances, "InductionMotor": lambda path: MOTOR}


@pytest.mark.parametrize("model", list(TOLERANCES))
def test_the_default_experiment_matches_the_reference_the_fmu_carries(model, tmp_path):
    path = built(model)
    with zipfile.ZipFile(path) as fmu:
        for suffix in ("_in.csv", "_ref.csv"):
            carried = fmu.read(f"documentation/{model}{suffix}")
            assert carried == (ROOT / "docs" / "fmu" / f"{model}{suffix}").read_bytes(), suffix
            (tmp_path / f"{model}{suffix}").write_bytes(carried)
    output = tmp_path / f"{model}_out.csv"
    # `fmpy simulate` of the venv's fmpy (its console script runs fmpy.cli as `python -m fmpy` does)
    command = ["simulate", path, "--input-file", str(tmp_path / f"{model}_in.csv"), "--output-file", str(output)]
    subprocess.run([sys.executable, "-m", "fmpy", *command], check=True, capture_output=True)
    result = read_csv(str(output))
    reference = read_csv(str(tmp_path / f"{model}_ref.csv"))
    assert result["time"][-1] == 20.0
    np.testing.assert_allclose(result["time"], reference["time"], rtol=0, atol=1e-12)
    outputs = [name for name in result.dtype.names if name != "time"]
    tolerances = TOLERANCES[model](path)
    assert sorted(outputs) == sorted(tolerances), "every output has its stated tolerance"
    for name in outputs:
        deviation = np.abs(result[name] - reference[name])
        worst = int(np.argmax(deviation))
        assert (
            deviation[worst] <= tolerances[name]
        ), f"{name} at t = {result['time'][worst]}: {result[name][worst]} vs reference {reference[name][worst]}"


def test_the_references_show_a_run_up():
    screen = read_csv(str(ROOT / "docs" / "fmu" / "SuspendedScreen_ref.csv"))
    motor = read_csv(str(ROOT / "docs" / "fmu" / "InductionMotor_ref.csv"))
    assert np.all(np.isfinite(screen["omega"])) and screen["omega"][-1] < -50, "the moment runs the vibrator up"
    assert motor["M_peak"][-1] > 100 and motor["M"][-1] == 0.0, "the switch-on jolt, and no moment after t_off"
