"""`fmpy simulate` of every packaged FMU's default experiment (target/fmu: SuspendedScreen.fmu,
InductionMotor.fmu and each layout's SuspendedScreen_CxL.fmu), driven by the input file the FMU
carries (documentation/<model>_in.csv: the screen by a start-up moment, the motor by an omega
profile), against the reference result it carries (documentation/<model>_ref.csv): the command
any user of fmpy runs to check an FMU against its reference, run here as such.

Each DefaultExperiment has at most 1000 steps of its stepSize. fmpy doubles the declared step
until a run has at most 1000 steps, so it runs such an experiment at the declared step, as
fmusim does at any length: the reference is the run both make. A run's results match the
reference within 1e-6 of each output's swing (max - min over the run), so that a change of the
model that moves a result fails here until the reference is written again:

    fmpy simulate target/fmu/<model>.fmu --input-file docs/fmu/<model>_in.csv \
        --output-file docs/fmu/<model>_ref.csv

(then scripts/build-fmus packages it; a layout's reference is written so by
scripts/build-fmus --layout CxL).
"""

import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.util import read_csv

from fmus import built
from screen_fmu.paths import FMU_DIR, ROOT

# The two FMUs of the pair, and every layout's FMU that scripts/build-fmus --layout has packaged.
DEFAULTS = ["SuspendedScreen", "InductionMotor"]
LAYOUTS = sorted(path.stem for path in FMU_DIR.glob("SuspendedScreen_*.fmu"))
# The most steps fmpy runs at the declared stepSize.
MAX_STEPS = 1000
# A result's largest accepted difference from the reference: this share of the column's swing,
# and for a column constant over the reference run this absolute difference (SI units).
RELATIVE = 1e-6
CONSTANT = 1e-12


def carried_files(model, path, folder):
    """The input and reference files the FMU carries, written to `folder`; those of the two
    default FMUs are the bytes of docs/fmu/, a layout's input is the screen's."""
    with zipfile.ZipFile(path) as fmu:
        for suffix in ("_in.csv", "_ref.csv"):
            carried = fmu.read(f"documentation/{model}{suffix}")
            if model in DEFAULTS:
                assert carried == (ROOT / "docs" / "fmu" / f"{model}{suffix}").read_bytes(), suffix
            (folder / f"{model}{suffix}").write_bytes(carried)
    if model not in DEFAULTS:
        assert (folder / f"{model}_in.csv").read_bytes() == (
            ROOT / "docs" / "fmu" / "SuspendedScreen_in.csv"
        ).read_bytes()
    return folder / f"{model}_in.csv", folder / f"{model}_ref.csv"


def declared_times(path):
    """The communication points of the FMU's DefaultExperiment at its declared stepSize, which
    has at most MAX_STEPS steps of it, a whole number."""
    experiment = read_model_description(path).defaultExperiment
    start, stop, step = float(experiment.startTime), float(experiment.stopTime), float(experiment.stepSize)
    steps = round((stop - start) / step)
    assert np.isclose(steps * step, stop - start, rtol=0, atol=1e-12), "the run is a whole number of steps"
    assert steps <= MAX_STEPS, f"{steps} steps of {step} s: fmpy would run this experiment at a longer step"
    return start + np.arange(steps + 1) * step


def relative_deviations(result, reference):
    """Each output's largest difference from the reference, as a share of its bound: at most 1
    passes."""
    shares = {}
    for name in reference.dtype.names[1:]:
        swing = np.ptp(reference[name])
        bound = RELATIVE * swing if swing > 0 else CONSTANT
        shares[name] = float(np.max(np.abs(result[name] - reference[name]))) / bound
    return shares


@pytest.mark.parametrize("model", DEFAULTS + LAYOUTS)
def test_the_default_experiment_at_its_declared_step_gives_the_reference_the_fmu_carries(model, tmp_path):
    path = built(model)
    inputs, carried = carried_files(model, path, tmp_path)
    output = tmp_path / f"{model}_out.csv"
    # `fmpy simulate` of the venv's fmpy (its console script runs fmpy.cli as `python -m fmpy` does)
    command = ["simulate", path, "--input-file", str(inputs), "--output-file", str(output)]
    subprocess.run([sys.executable, "-m", "fmpy", *command], check=True, capture_output=True)
    result, reference = read_csv(str(output)), read_csv(str(carried))
    times = declared_times(path)
    np.testing.assert_allclose(result["time"], times, rtol=0, atol=1e-12)
    np.testing.assert_allclose(reference["time"], times, rtol=0, atol=1e-12)
    assert result.dtype.names == reference.dtype.names, "the reference has every output, in fmpy's order"
    shares = relative_deviations(result, reference)
    worst = max(shares, key=shares.get)
    steps = f"{len(times) - 1} steps of {times[1] - times[0]:g} s"
    print(f"{model}: {steps}; largest deviation {shares[worst]:.3g} of the bound ({worst})")
    for name, share in shares.items():
        at = int(np.argmax(np.abs(result[name] - reference[name])))
        assert (
            share <= 1.0
        ), f"{name} at t = {result['time'][at]}: {result[name][at]} vs reference {reference[name][at]}"


def test_the_references_show_a_run_up():
    screen = read_csv(str(ROOT / "docs" / "fmu" / "SuspendedScreen_ref.csv"))
    motor = read_csv(str(ROOT / "docs" / "fmu" / "InductionMotor_ref.csv"))
    assert np.all(np.isfinite(screen["omega"])) and screen["omega"][-1] < -50, "the moment runs the vibrator up"
    assert motor["M_peak"][-1] > 100 and motor["M"][-1] == 0.0, "the switch-on jolt, and no moment after t_off"
