"""`fmpy simulate` of the default experiment, driven by data/drive_moment.csv (a start-up with a
prescribed moment), against the reviewed result data/SuspendedScreen_out.csv.

The reference was written by
    fmpy simulate target/fmu/SuspendedScreen.fmu --input-file tests/python/data/drive_moment.csv \
        --output-file tests/python/data/SuspendedScreen_out.csv
and is replaced the same way when a change of the model is meant to change the result.
"""

import numpy as np
from fmpy import simulate_fmu
from fmpy.util import read_csv

import master
from conftest import DATA

# Per column: the largest difference accepted (SI units). About 1 % of each quantity's swing
# in steady operation, and of the energies over the run.
TOLERANCES = {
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
    "x_layer1": 1e-3,
    "x_layer2": 1e-3,
    "x_layer3": 1e-3,
    "x_layer4": 1e-3,
    "E_mech": 1.0,
    "W_drive": 1.0,
    "D_bearing": 1.0,
    "D_rope": 1.0,
    "D_impact": 1.0,
    "D_friction": 1.0,
    # The feed elements fly a few millimetres above the sieve.
    **{f"y_{i}{j}": 1e-4 for i in range(1, 5) for j in range(1, 5)},
    **{f"y_sieve{j}": 3e-5 for j in range(1, 5)},
    # The running measures: amplitudes and maxima as the displacements, means as their quantities.
    **{q: 3e-5 for q in master.SCREEN_MEASURES if not q.endswith("_mean")},
    "omega_mean": 1e-1,
    "v_transport_mean": 5e-3,
}


def test_the_default_experiment_matches_the_reference(fmu_path):
    result = simulate_fmu(fmu_path, input=read_csv(str(DATA / "drive_moment.csv")))
    reference = read_csv(str(DATA / "SuspendedScreen_out.csv"))
    assert result["time"][-1] == 20.0
    np.testing.assert_allclose(result["time"], reference["time"], rtol=0, atol=1e-12)
    outputs = [name for name in result.dtype.names if name != "time"]
    assert sorted(outputs) == sorted(TOLERANCES), "every output has its stated tolerance"
    for name in outputs:
        deviation = np.abs(result[name] - reference[name])
        worst = int(np.argmax(deviation))
        assert (
            deviation[worst] <= TOLERANCES[name]
        ), f"{name} at t = {result['time'][worst]}: {result[name][worst]} vs reference {reference[name][worst]}"
    assert np.all(np.isfinite(result["omega"])) and result["omega"][-1] < -50, "the drive runs the vibrator up"
