"""Synthetic records for the tests of the Python logic without an FMU: a run shaped as the
pair's (`master.Record` with the screen's measures and the motor's peaks), its speed and
measures given as plain functions of time."""

import numpy as np

from screen_fmu import master

# The screen's parameters a summary reads (g and beta for the throw number).
PARAMETERS = {"g": 9.81, "beta": 0.2618}
MEASURES = ("A_x", "A_y", "A_x_rev", "A_y_rev", "omega_mean", "v_transport_mean")
MAXIMA = ("x_max", "y_max", "alpha_max", "x_max_since", "y_max_since", "alpha_max_since")


def run(stop, t_off, step=0.01, rest=None, omega_s=-100.0, run_up=1.0, current=10.0):
    """A run from 0 to `stop` (or to rest at `rest`, when the record stops): the speed rises
    linearly to omega_s over `run_up` s from 0, holds, and falls linearly after `t_off` to zero
    at `rest` (or more slowly when `rest` is None: still turning at the stop); the measures are
    constant once run up (A_x 4 mm, A_y 3 mm), the maxima grow with time, the current is `current`
    while the supply is on."""
    t = np.arange(int(round(stop / step)) + 1) * step
    fall = (rest or 10 * stop) - t_off
    coasting = np.where(t > t_off, np.clip(1 - (t - t_off) / fall, 0.0, 1.0), 1.0)
    omega = omega_s * np.clip(t / run_up, 0.0, 1.0) * coasting
    if rest is not None:
        t, omega = t[t <= rest + 1e-9], omega[t <= rest + 1e-9]
        omega[-1] = -1e-3 * np.sign(omega_s)  # the first reversal, where the pair stops
    steady = t >= run_up
    columns = {
        "t": t,
        "M": np.zeros_like(t),
        "omega": omega,
        "A_x": 4e-3 * steady,
        "A_y": 3e-3 * steady,
        "A_x_rev": 4e-3 * steady,
        "A_y_rev": 3e-3 * steady,
        "omega_mean": omega,
        "v_transport_mean": 0.1 * steady,
        **{name: 1e-3 * t for name in MAXIMA[:3]},
        **{name: 1e-3 * np.clip(t - t_off, 0.0, None) for name in MAXIMA[3:]},
        "drive_M_peak": np.full_like(t, 120.0),
        "drive_I_s_peak": np.full_like(t, current),
    }
    record = master.Record(list(columns))
    record.rows.extend(np.column_stack(list(columns.values())).tolist())
    return record
