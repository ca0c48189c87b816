"""The two FMUs coupled three ways agree at a 1 ms communication step: the fmpy master, the
libcosim engine (scripts/osp/) and the monolithic run with the motor inside the screen's
integrator. Steady speed within 0.5 %, steady amplitudes within 2 %, start-up maxima within
10 %; and the main command writes its CSV, its PNG and its summary."""

import json
import subprocess
import sys

import pytest
from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))
import cosim_study  # noqa: E402
import libcosim_run  # noqa: E402
import main as main_job  # noqa: E402

# A shortened start-up: the resonance is passed within 1 s, the steady state is measured over
# the 2 s before the (late) switch-off.
T_OFF = STOP = 10.0
STEP_NS = 1_000_000


@pytest.fixture(scope="module", params=["dq", "kloss"])
def runs(request):
    motor = request.param
    case = cosim_study.case(motor, 0.2, T_OFF, STOP)
    return {
        "monolithic": cosim_study.monolithic(motor, 0.2, t_off=T_OFF, stop=STOP),
        "fmpy": main_job.summary(main_job.cosimulate(case, STEP_NS * 1e-9)[0], T_OFF),
        "libcosim": main_job.summary(libcosim_run.run(STEP_NS, STOP, case["screen"], case["motor"]), T_OFF),
    }


@pytest.mark.parametrize("run", ["fmpy", "libcosim"])
def test_the_cosimulations_agree_with_the_monolithic_run(runs, run):
    reference, m = runs["monolithic"], runs[run]
    for quantity, tolerance in [("omega", 0.005), ("A_x", 0.02), ("A_y", 0.02), ("x_start_up", 0.10),
                                ("y_start_up", 0.10), ("alpha_start_up", 0.10)]:
        assert m[quantity] == pytest.approx(reference[quantity], rel=tolerance), (run, quantity, m, reference)


def test_the_two_engines_agree_with_each_other(runs):
    for quantity in ("omega", "A_x", "A_y", "x_start_up", "y_start_up", "alpha_start_up"):
        assert runs["fmpy"][quantity] == pytest.approx(runs["libcosim"][quantity], rel=0.02), quantity


def run_main(tmp_path, *args):
    command = [sys.executable, str(ROOT / "scripts" / "main.py"), "--out", str(tmp_path), *args]
    return subprocess.run(command, capture_output=True, text=True, check=True).stdout


def test_the_main_command_writes_its_csv_png_and_summary(tmp_path):
    out = run_main(tmp_path, "--t-off", "2", "--stop", "3")
    header = (tmp_path / "main.csv").read_text().splitlines()[0].split(",")
    for column in ("t", "M", "omega", "x", "y", "alpha", "drive_I_s"):
        assert column in header
    assert (tmp_path / "main.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for line in ("steady (0 s to 2 s): A_x =", "start-up maxima:", "coasting maxima:", "coasting time:",
                 "peak motor moment:", "peak stator current:"):
        assert line in out, out


def test_scenarios_by_name_and_by_file(tmp_path):
    out = run_main(tmp_path, "--scenario", "braked-stop", "--t-off", "2", "--stop", "3")
    assert "coasting maxima against free coasting:" in out, out
    scenario = tmp_path / "case.json"
    scenario.write_text(json.dumps({"screen": {"feed_ratio": 0.1}, "motor": {"drive_model": 1}, "stop": 2.5}))
    out = run_main(tmp_path, "--scenario", str(scenario), "--t-off", "2")
    assert "feed 0.1, kloss motor" in out and "simulated 2.50 s" in out, out
