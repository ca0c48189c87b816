"""The single cases of the paper reproduction, each a pure function of a JSON-able spec, run
through the SuspendedScreen FMU (fmpy) with the Kloss drive in the loop. They run on Dask
workers: nothing here touches the report, and each returns plain numbers (and short traces).

Every case is a co-simulation on `master.run`: the screen and the InductionMotor FMU with its
Kloss law (drive_model 1), each input extrapolated with the other FMU's output derivative
(d omega/dt, dM/dt), at the communication step of scripts/main.py; a half-turn trial (a
constant moment, no drive FMU) steps at FINE_STEP to stop in time. The figures are the
screen's own measures, sampled inside the FMU from its dense output whatever the step; only
the feed's flights (and the column figures' traces) are read from samples, taken every
FINE_STEP over the steady window.
"""

import functools
import hashlib
import math
import os
import tempfile

import numpy as np
from fmpy import read_model_description

import master

# The communication step, and the finer one for FINE_FOR s after each switching of the supply
# (the start and the switch-off), as scripts/main.py.
STEP = 1e-2
FINE_STEP, FINE_FOR = 1e-3, 0.5
# the steady window [10, 12] s, sampled every FINE_STEP for the feed's load on the sieve
STEADY_FINE = (10.0, 10.5, 11.0, 11.5)
# the feed elements' normal displacements (y_ij: layer i from the sieve up, column j) and the
# sieve's under each column, sampled only for the traces of the column figures
COLUMN_OUTPUTS = [f"y_{i}{j}" for i in range(1, 5) for j in range(1, 5)] + [f"y_sieve{j}" for j in range(1, 5)]
MR_INCREASED = {11.0: 0.2, 20.0: 0.3}  # docs/model.md: the "increased resistance" of Table 3
KLOSS = 1  # the motor FMU's drive_model of the Kloss law
# a spec's drive keys -> the motor FMU's parameters
DRIVE_PARAMETERS = {"omega_s": "omega_s", "m_k": "M_k", "s_k": "s_k", "sense": "sense"}

_FMU_FILES = {}


def fmu_file(fmu):
    """A path to the FMU: `fmu` is a path, or the FMU's bytes (a remote cluster gets those)."""
    if isinstance(fmu, (str, os.PathLike)):
        return str(fmu)
    key = hashlib.sha256(fmu).hexdigest()
    if key not in _FMU_FILES or not os.path.exists(_FMU_FILES[key]):
        fd, path = tempfile.mkstemp(suffix=".fmu", prefix="repro-")
        with os.fdopen(fd, "wb") as f:
            f.write(fmu)
        _FMU_FILES[key] = path
    return _FMU_FILES[key]


@functools.lru_cache(maxsize=None)
def default(path, name):
    """The start value of a variable in the FMU's modelDescription."""
    v = next(v for v in read_model_description(path).modelVariables if v.name == name)
    return float(v.start)


def start_values(spec, screen_fmu):
    """Screen start values of a spec: unbalance, feed and any overridden parameters."""
    m_n = float(spec["m_n"])
    start = {"m_n": m_n, "feed_ratio": float(spec["feed"])}
    for name, value in spec.get("params", {}).items():
        start[name] = value
    for name, factor in spec.get("scale", {}).items():
        start[name] = start.get(name, default(screen_fmu, name)) * factor
    return start


def drive_sense(spec, motor_fmu):
    return float(spec.get("drive", {}).get("sense", default(motor_fmu, "sense")))


def cosimulate(fmus, spec, stop, t_off, fine_from=(), **options):
    """Kloss drive and screen from the rest state to `stop`, the supply off at `t_off` (from
    when the screen's `*_max_since` count), on master.run with `options`: its Record."""
    screen_fmu, motor_fmu = (fmu_file(f) for f in fmus)
    screen = master.Slave(screen_fmu, "screen", dict(start_values(spec, screen_fmu), t_since=t_off))
    motor_start = {"drive_model": KLOSS, "t_off": t_off}
    motor_start.update((DRIVE_PARAMETERS[k], v) for k, v in spec.get("drive", {}).items())
    motor = master.Slave(motor_fmu, "motor", motor_start)
    points = master.grid(stop, STEP, FINE_STEP, (0.0, t_off) + tuple(fine_from), FINE_FOR)
    try:
        return master.run(screen, motor, stop, STEP, derivatives=True, points=points, **options)
    finally:
        screen.close()
        motor.close()


def row_at(arr, t):
    return arr[int(np.argmin(np.abs(arr[:, 0] - t)))]


def window(names, row, g=9.81, beta=math.radians(15.0)):
    """The screen's measures over the 2 s before `row`, and the throw number k_p of docs/model.md."""
    a_y, omega = row[names.index("A_y")], row[names.index("omega_mean")]
    return {"A_x": float(row[names.index("A_x")]), "A_y": float(a_y), "omega": float(omega),
            "k_p": float(a_y * omega**2 / (g * math.cos(beta))),
            "v_transport": float(row[names.index("v_transport_mean")])}


def steady_case(spec, fmu):
    """Steady state (docs/model.md): 12 s from rest, measured over [10, 12] s; the run goes on to
    `spec["stop"]` so that the later 2-s windows give the window-to-window scatter."""
    stop = float(spec.get("stop", 12.0))
    extra = ["F_sieve"] + (COLUMN_OUTPUTS if spec.get("trace") else [])
    record = cosimulate(fmu, spec, stop, stop, fine_from=STEADY_FINE, extra=extra)
    names, arr = record.names, record.array()
    t = arr[:, 0]
    windows = [window(names, row_at(arr, end)) for end in np.arange(12.0, stop + 1e-9, 2.0)]
    out = dict(windows[0])
    out["windows"] = windows
    sel = (t >= 10.0 - 1e-9) & (t <= 12.0 + 1e-9)
    out.update(stroke_measures(arr[sel], names))
    if spec.get("trace"):
        keep = (t >= 12.0 - 0.3) & (t <= 12.0 + 1e-9)
        out["trace"] = {n: arr[keep, names.index(n)].tolist()
                        for n in ("t", "x", "y", "alpha", "phi", "F_sieve") + tuple(COLUMN_OUTPUTS)}
        out["trace_rest"] = {n: float(arr[0, names.index(n)]) for n in COLUMN_OUTPUTS}
    return out


def stroke_measures(arr, names):
    """How regular the feed's flights are, from the feed's load on the sieve F_sieve: its
    waveform resampled on a grid of vibrator phase for each complete revolution; d1 (d2) is
    the mean difference between a revolution's waveform and the next (next but one), relative
    to the waveform's mean magnitude. A single-stroke motion repeats every revolution (d1
    small); a double-stroke one every two (d2 < d1). Also: the share of time the sieve carries
    less than a tenth of the feed's mean load (the feed mostly in flight)."""
    t, phi, f = arr[:, 0], arr[:, names.index("phi")], arr[:, names.index("F_sieve")]
    turn = -phi / (2 * np.pi) if phi[-1] < phi[0] else phi / (2 * np.pi)
    first, last = math.ceil(turn[0]), math.floor(turn[-1])
    grid = 64
    waves = []
    for r in range(first, last):
        u = np.linspace(r, r + 1, grid, endpoint=False)
        waves.append(np.interp(u, turn, f))
    waves = np.array(waves)
    scale = float(np.mean(np.abs(f))) or 1.0
    if len(waves) < 3:
        return {"d1": float("nan"), "d2": float("nan"), "flight_share": float("nan")}
    d1 = float(np.mean(np.abs(waves[1:] - waves[:-1])) / scale)
    d2 = float(np.mean(np.abs(waves[2:] - waves[:-2])) / scale)
    flight = float(np.mean(f < 0.1 * scale))
    return {"d1": d1, "d2": d2, "flight_share": flight}


def transient_case(spec, fmu):
    """Start-up from rest, supply off at t_off, coasting to the first reversal of omega; the
    start-up maxima as the screen reads them at t_off, the coasting maxima at the end."""
    t_off = float(spec["t_off"])
    record = cosimulate(fmu, spec, t_off + 120.0, t_off, stop_when_reversed_after=t_off)
    names, arr = record.names, record.array()
    at_off, end = row_at(arr, t_off), arr[-1]
    out = {}
    for q in ("x", "y", "alpha"):
        out[f"{q}_start_up"] = float(at_off[names.index(f"{q}_max")])
        out[f"{q}_coasting"] = float(end[names.index(f"{q}_max_since")])
    out["coasting_time"] = float(end[0] - t_off)
    if spec.get("trace"):
        out["trace"] = {"t": arr[:, 0].tolist(), "omega": arr[:, names.index("omega")].tolist()}
    return out


def half_turn_trial(fmu, spec, moment, sense):
    """Does a constant moment (of the drive's sense) lift the unbalance over the top within
    10 s? Stops as soon as omega reverses (or the constant resistance M_r holds the rotor):
    with a constant moment no later swing gets further."""
    screen_fmu = fmu_file(fmu[0])
    screen = master.Slave(screen_fmu, "screen", start_values(spec, screen_fmu))
    beta = float(spec.get("params", {}).get("beta", default(screen_fmu, "beta")))

    def over_the_top(row):
        # the unbalance hangs at phi + beta = -pi/2; the top is -3pi/2 (negative sense) or +pi/2
        phi = row["phi"] + beta
        return phi <= -1.5 * np.pi if sense < 0 else phi >= 0.5 * np.pi

    moved = []

    def decided(row):
        # once moving, the swing ends when omega falls to (about) zero: reversed, or held by M_r
        # (then the bearing's stick-slip keeps omega near zero without reversing it)
        if over_the_top(row):
            return True
        if sense * row["omega"] > 1e-4:
            moved.append(True)
            return False
        return bool(moved)

    try:
        # a constant moment couples nothing: the step only sets how often the outcome is looked
        # at, fine enough to stop before the rotor sticks (a long step into the bearing's stick
        # can take the FMU minutes)
        record = master.run(screen, lambda t, omega: sense * moment, 10.0, FINE_STEP, stop_when=decided)
    finally:
        screen.close()
    return bool(over_the_top({"phi": record.rows[-1][record.names.index("phi")]}))


def half_turn_case(spec, fmu):
    """The minimal constant moment for the first half-turn, by bisection to `tol` N·m."""
    m_n = float(spec["m_n"])
    sense = drive_sense(spec, fmu_file(fmu[1]))
    weight = m_n * 9.81 * 0.1
    tol = float(spec.get("tol", 0.01))
    lo, hi = 0.6 * weight, 0.85 * weight + 3.0 * float(spec.get("params", {}).get("M_r", 0.0)) + 0.5
    trials = 0
    if "bracket" in spec:
        lo, hi = spec["bracket"]
    assert not half_turn_trial(fmu, spec, lo, sense), "lower bracket lifts the unbalance"
    assert half_turn_trial(fmu, spec, hi, sense), "upper bracket does not lift the unbalance"
    trials += 2
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        trials += 1
        if half_turn_trial(fmu, spec, mid, sense):
            hi = mid
        else:
            lo = mid
    return {"M_min": float(hi), "M_fail": float(lo), "trials": trials}


def run_task(spec, fmu):
    kind = spec["kind"]
    if kind == "steady":
        return steady_case(spec, fmu)
    if kind == "transient":
        return transient_case(spec, fmu)
    if kind == "half_turn":
        return half_turn_case(spec, fmu)
    if kind == "half_turn_trial":
        return half_turn_trial(fmu, spec, float(spec["moment"]), drive_sense(spec, fmu_file(fmu[1])))
    raise ValueError(kind)
