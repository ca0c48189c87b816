"""The running maxima bound the values they measure at every communication point, whatever the
step: the screen's `x_max`, `y_max`, `alpha_max` (and the `*_max_since` ones from `t_since`) bound
`|x − x0|`, `|y − y0|`, `|alpha − alpha0|`, the motor's `M_peak` and `I_s_peak` bound `|M|` and
`I_s`, at steps below, at and above the measures' sampling interval (0.25 ms), driven by the
input each FMU carries (docs/fmu/<model>_in.csv)."""

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.util import read_csv

from screen_fmu.paths import ROOT

STEPS = (1e-4, 1e-3, 1e-2)
# The start-up through the suspension's resonances (the screen) and the motor's run-up.
STOP = 4.0
T_SINCE = 1.0


def run(path, model, step, **start):
    inputs = read_csv(str(ROOT / "docs" / "fmu" / f"{model}_in.csv"))
    return simulate_fmu(path, step_size=step, output_interval=step, stop_time=STOP, input=inputs, start_values=start)


@pytest.mark.parametrize("step", STEPS)
def test_the_screens_maxima_bound_its_deviations_at_every_point(fmu_path, step):
    result = run(fmu_path, "SuspendedScreen", step, t_since=T_SINCE)
    since = result["time"] >= T_SINCE
    for name in ("x", "y", "alpha"):
        deviation = np.abs(result[name] - result[name][0])
        assert deviation.max() > 1e-4, f"{name} moves in the start-up"
        excess = deviation - result[f"{name}_max"]
        assert excess.max() <= 0.0, f"{name}: |{name} - {name}0| exceeds {name}_max by {excess.max():.3g} at {step} s"
        excess_since = deviation[since] - result[f"{name}_max_since"][since]
        assert excess_since.max() <= 0.0, f"{name}: exceeds {name}_max_since by {excess_since.max():.3g}"


@pytest.mark.parametrize("step", STEPS)
def test_the_motors_peaks_bound_its_moment_and_current_at_every_point(motor_path, step):
    result = run(motor_path, "InductionMotor", step)
    for value, peak in ((np.abs(result["M"]), result["M_peak"]), (result["I_s"], result["I_s_peak"])):
        assert value.max() > 1.0, "the motor runs up"
        assert (value - peak).max() <= 0.0, f"a value exceeds its peak by {(value - peak).max():.3g} at {step} s"
