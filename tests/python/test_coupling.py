"""How the two FMUs are coupled (screen_fmu.master), and what the coupled pair gives.

At each communication point the drive reads the screen's speed and the screen the drive's
moment: the Kloss law's moment is its law of the speed the screen gave, and over a step the
screen's drive work W_drive (docs/model.md, W_drive' = M·phi') grows by the moment it was given
times its rotation, plus, with output derivatives, the part of the moment's rate (dM/dt of the
drive, which the Kloss law makes of the screen's d omega/dt). Three couplings at 1 ms agree with
the monolithic run within the step study of docs/coupling.md; the main command's CSV, summary and scenarios
are those of its run."""

import csv
import json
import re
import subprocess
import sys

import numpy as np
import pytest

from kloss import kloss
from screen_fmu import master
from screen_fmu.case import DRIVE_MODELS, Steps
from screen_fmu.slave import Slave
from screen_fmu.studies import communication_step

H = 1e-3
# A shortened start-up: the resonance is passed within 1 s, the steady state is measured over
# the 2 s before the (late) switch-off.
T_OFF = STOP = 10.0
STEP_NS = 1_000_000
QUANTITIES = ("omega", "A_x", "A_y", "x_start_up", "y_start_up", "alpha_start_up")
# docs/coupling.md, "The communication step": at 1 ms the largest deviation of any figure from the
# monolithic run is 0.0 % with output derivatives (fmpy), 0.2 % (dq) and 0.4 % (Kloss) with the
# inputs held (libcosim, its feedthrough one step late); twice to five times that, for the
# shortened case.
TOLERANCE = {"fmpy": 0.005, "libcosim": 0.01}


def kloss_pair(fmu_path, motor_path, derivatives):
    screen = Slave(fmu_path, "screen")
    motor = Slave(motor_path, "motor", {"drive_model": DRIVE_MODELS["kloss"], "t_off": 1e6})
    try:
        return master.run(screen, motor, 2.0, H, derivatives=derivatives, extra=["W_drive"])
    finally:
        screen.close()
        motor.close()


def work_beyond_the_held_moment(record):
    """Per step: the screen's drive work less the moment at the step's start times its rotation,
    and the part of a moment changing linearly to the next point's, 1/2·dM·dphi."""
    moment, phi = record.column("M"), record.column("phi")
    beyond = np.diff(record.column("W_drive")) - moment[:-1] * np.diff(phi)
    return beyond, 0.5 * np.diff(moment) * np.diff(phi)


def test_the_drive_reads_the_screens_speed_and_the_screen_the_drives_moment(fmu_path, motor_path):
    record = kloss_pair(fmu_path, motor_path, derivatives=False)
    law = kloss(motor_path)
    expected = [law(omega) for omega in record.column("omega")]
    # the same expression as the FMU's (test_motor.py checks it to 1e-12)
    assert record.column("drive_M") == pytest.approx(expected, rel=1e-12, abs=1e-12)
    assert np.array_equal(record.column("M"), record.column("drive_M"))
    # With M held, W_drive − M·phi is a linear invariant of the step, which every Runge–Kutta
    # step keeps exactly: the difference is rounding.
    beyond, _ = work_beyond_the_held_moment(record)
    assert np.max(np.abs(beyond)) <= 1e-9 * np.max(np.abs(np.diff(record.column("W_drive"))))


def test_output_derivatives_extrapolate_the_moment_over_the_step(fmu_path, motor_path):
    beyond, linear = work_beyond_the_held_moment(kloss_pair(fmu_path, motor_path, derivatives=True))
    # dM/dt·∫tau·omega dtau against 1/2·dM·dphi: both take the moment linear over the step and the
    # latter omega constant, which at 1 ms in the start-up differ by about 2 %; a moment held
    # (no derivative passed either way) gives 0.
    assert float(beyond @ linear / (linear @ linear)) == pytest.approx(1.0, abs=0.05)


@pytest.fixture(scope="module", params=["dq", "kloss"])
def runs(request):
    motor = request.param
    case = communication_step.case(motor, t_off=T_OFF, stop=STOP)
    return {
        "monolithic": communication_step.monolithic(case),
        "fmpy": communication_step.fmpy(case, Steps.fixed(STEP_NS * 1e-9))[0],
        "libcosim": communication_step.on_libcosim(case, STEP_NS),
    }


@pytest.mark.parametrize("run", ["fmpy", "libcosim"])
def test_the_cosimulations_agree_with_the_monolithic_run(runs, run):
    reference, m = runs["monolithic"], runs[run]
    for quantity in QUANTITIES:
        assert m[quantity] == pytest.approx(reference[quantity], rel=TOLERANCE[run]), (run, quantity, m, reference)


def run_main(tmp_path, *args):
    command = [sys.executable, "-m", "screen_fmu", "main", "--out", str(tmp_path), *args]
    out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    with open(tmp_path / "main.csv") as f:
        rows = list(csv.reader(f))
    table = np.array(rows[1:], dtype=float)
    return out, {name: table[:, i] for i, name in enumerate(rows[0])}


def printed(out, line, label):
    """The number after `label = ` in the main command's summary line that starts with `line`
    (or after `line: ` itself)."""
    text = next(row for row in out.splitlines() if row.startswith(line))
    match = re.search(rf"(?:^|\s){re.escape(label)} = (\S+)" if label else rf"^{re.escape(line)}: (\S+)", text)
    return float(match.group(1))


def test_the_main_command_summarises_its_own_run(tmp_path):
    out, c = run_main(tmp_path, "--t-off", "2", "--stop", "3")
    assert (tmp_path / "main.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert np.array_equal(c["M"], c["drive_M"]), "the screen takes the drive's moment"
    at_off = np.nonzero(c["t"] <= 2.0 + 1e-9)[0][-1]
    assert printed(out, "steady", "A_x") == pytest.approx(c["A_x"][at_off], abs=5e-6)
    assert printed(out, "start-up maxima", "y") == pytest.approx(c["y_max"][at_off], abs=5e-6)
    assert printed(out, "coasting maxima", "alpha") == pytest.approx(c["alpha_max_since"][-1], abs=5e-6)
    # 1 s after the switch-off the vibrator still turns: no coasting time, its speed at the stop
    assert printed(out, "coasting time: not at rest by the stop at 3 s,", "omega") == pytest.approx(
        c["omega"][-1], abs=5e-3
    )
    assert printed(out, "peak motor moment", None) == pytest.approx(c["drive_M_peak"][-1], abs=0.05)
    # the supply off, the stator carries no current
    assert np.max(np.abs(c["drive_I_s"][c["t"] >= 2.5])) < 1e-2


def test_scenarios_by_name_and_by_file(tmp_path):
    out, c = run_main(tmp_path, "--scenario", "braked-stop", "--t-off", "2", "--stop", "3")
    assert "coasting maxima against free coasting:" in out, out
    # DC injection after the switch-off: a stator current and a braking moment (against omega)
    after = c["t"] >= 2.5
    assert np.mean(np.abs(c["drive_I_s"][after])) > 1.0
    assert np.all(c["M"][after] * c["omega"][after] <= 0.0)
    scenario = tmp_path / "case.json"
    scenario.write_text(
        json.dumps({"screen": {"feed_ratio": 0.1}, "motor": {"drive_model": DRIVE_MODELS["kloss"]}, "stop": 2.5})
    )
    out, c = run_main(tmp_path, "--scenario", str(scenario), "--t-off", "2")
    assert "feed 0.1, kloss motor" in out, out
    assert c["t"][-1] == pytest.approx(2.5)
    assert not np.any(c["drive_I_s"]), "the Kloss law has no current"
