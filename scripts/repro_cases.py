"""The single cases of the paper reproduction, each a pure function of a JSON-able spec, run
through the SuspendedScreen FMU (fmpy) with the Kloss drive in the loop. They run on Dask
workers: nothing here touches the report, and each returns plain numbers (and short traces).

The co-simulation loop is the one of `master.run` (Jacobi coupling with a zero-order hold:
the drive reads omega(t_k), both hold their inputs over [t_k, t_k + h]); it is written out
here so that extra outputs (the feed's load on the sieve) are sampled and so that a half-turn
trial can stop as soon as its outcome is known.
"""

import hashlib
import math
import os
import tempfile

import numpy as np

import master
import measure

STEP = 1e-3  # communication step, s (as scripts/main.py)
OUTPUTS = ["x", "y", "alpha", "phi", "omega", "F_sieve", "x_layer1", "x_layer2", "x_layer3", "x_layer4"]
# the feed elements' normal displacements (y_ij: layer i from the sieve up, column j) and the
# sieve's under each column, sampled only for the traces of the column figures
COLUMN_OUTPUTS = [f"y_{i}{j}" for i in range(1, 5) for j in range(1, 5)] + [f"y_sieve{j}" for j in range(1, 5)]
J_CN_20 = 0.15  # MODEL.md: the 20 kg case needs J_cn = 0.15 kg·m²
DEFAULT_DRIVE = {"omega_s": 104.72, "m_k": 60.0, "s_k": 0.25, "sense": -1}
MR_INCREASED = {11.0: 0.2, 20.0: 0.3}  # MODEL.md: the "increased resistance" of Table 3

_FMU_FILES = {}


def fmu_file(fmu):
    """A path to the FMU: `fmu` is a path, or the FMU's bytes (a remote cluster gets those)."""
    if isinstance(fmu, (str, os.PathLike)):
        return str(fmu)
    key = hashlib.sha256(fmu).hexdigest()
    if key not in _FMU_FILES or not os.path.exists(_FMU_FILES[key]):
        fd, path = tempfile.mkstemp(suffix=".fmu", prefix="screen-")
        with os.fdopen(fd, "wb") as f:
            f.write(fmu)
        _FMU_FILES[key] = path
    return _FMU_FILES[key]


def start_values(spec):
    """FMU start values of a spec: unbalance, feed and any overridden parameters."""
    m_n = float(spec["m_n"])
    start = {"m_n": m_n, "feed_ratio": float(spec["feed"])}
    if m_n > 15.0:
        start["J_cn"] = J_CN_20
    for name, value in spec.get("params", {}).items():
        start[name] = value
    if "J_cn_scale" in spec.get("scale", {}):
        start["J_cn"] = start.get("J_cn", 0.123) * spec["scale"]["J_cn_scale"]
    return start


def drive_of(spec, t_off=None):
    d = dict(DEFAULT_DRIVE, **spec.get("drive", {}))
    sense = float(d["sense"])
    return master.kloss(omega_s=sense * d["omega_s"], m_k=sense * d["m_k"], s_k=d["s_k"], t_off=t_off)


def simulate(fmu, spec, stop, t_off=None, record_from=0.0, every=1, reversal_after=None, extra=(), rest=None):
    """Kloss drive and screen from the rest state to `stop` (or to the first sign change of
    omega after `reversal_after`). Returns (names, rows) sampled every `every` steps from
    `record_from`, and running maxima of |q - q0| before and after t_off. `extra` outputs are
    sampled after OUTPUTS; a dict `rest` gets every output's value in the rest state."""
    screen = master.Slave(fmu_file(fmu), "screen", start_values(spec))
    drive = drive_of(spec, t_off)
    outputs = OUTPUTS + list(extra)
    refs = screen.refs(outputs)
    m_ref = screen.refs(["M"])
    i_omega = OUTPUTS.index("omega")
    idx = [OUTPUTS.index(n) for n in ("x", "y", "alpha")]
    values = screen.get(refs)
    if rest is not None:
        rest.update(zip(outputs, (float(v) for v in values)))
    q0 = np.array([values[i] for i in idx])
    dev = {"start_up": np.zeros(3), "coasting": np.zeros(3)}
    rows = []
    sense = 0.0
    t_end = None
    n = int(round(stop / STEP))
    for k in range(n + 1):
        t = k * STEP
        omega = values[i_omega]
        moment = drive(t, omega)
        phase = "coasting" if (t_off is not None and t >= t_off) else "start_up"
        d = np.abs(np.array([values[i] for i in idx]) - q0)
        dev[phase] = np.maximum(dev[phase], d)
        if t >= record_from - 1e-12 and k % every == 0:
            rows.append([t, moment] + list(values))
        if reversal_after is not None and t >= reversal_after:
            if sense == 0.0:
                sense = math.copysign(1.0, omega) if omega != 0.0 else 0.0
            elif omega * sense <= 0.0:
                t_end = t
                break
        if k == n:
            t_end = t
            break
        screen.fmu.setReal(m_ref, [moment])
        screen.step(t, STEP)
        values = screen.get(refs)
    screen.close()
    return ["t", "M"] + outputs, rows, dev, t_end


def steady_case(spec, fmu):
    """Steady state (MODEL.md): 12 s from rest, measured over [10, 12] s; the run goes on to
    `spec["stop"]` so that the later 2-s windows give the window-to-window scatter."""
    stop = float(spec.get("stop", 12.0))
    rest = {}
    extra = COLUMN_OUTPUTS if spec.get("trace") else ()
    names, rows, _, _ = simulate(fmu, spec, stop, record_from=10.0 - 0.05, extra=extra, rest=rest)
    record = master.Record(names, rows)
    arr = record.array()
    t = arr[:, 0]
    windows = []
    end = 12.0
    while end <= stop + 1e-9:
        sel = (t >= end - 2.0 - 1e-9) & (t <= end + 1e-9)
        windows.append(measure.steady(master.Record(names, arr[sel].tolist()), 2.0))
        end += 2.0
    out = {k: float(v) for k, v in windows[0].items()}
    out["windows"] = [{k: float(v) for k, v in w.items()} for w in windows]
    sel = (t >= 10.0 - 1e-9) & (t <= 12.0 + 1e-9)
    out.update(stroke_measures(arr[sel], names))
    if spec.get("trace"):
        keep = (t >= 12.0 - 0.3) & (t <= 12.0 + 1e-9)
        out["trace"] = {n: arr[keep, names.index(n)].tolist()
                        for n in ("t", "x", "y", "alpha", "phi", "F_sieve") + tuple(COLUMN_OUTPUTS)}
        out["trace_rest"] = {n: rest[n] for n in COLUMN_OUTPUTS}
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
    """Start-up from rest, supply off at t_off, coasting to the first reversal of omega."""
    t_off = float(spec["t_off"])
    every = 10
    names, rows, dev, t_end = simulate(
        fmu, spec, t_off + 120.0, t_off=t_off, every=every, record_from=0.0, reversal_after=t_off
    )
    out = {}
    for i, q in enumerate(("x", "y", "alpha")):
        out[f"{q}_start_up"] = float(dev["start_up"][i])
        out[f"{q}_coasting"] = float(dev["coasting"][i])
    out["coasting_time"] = float(t_end - t_off)
    if spec.get("trace"):
        arr = np.array(rows)
        out["trace"] = {"t": arr[:, 0].tolist(), "omega": arr[:, names.index("omega")].tolist()}
    return out


def half_turn_trial(fmu, spec, moment, sense):
    """Does a constant moment (of the drive's sense) lift the unbalance over the top within
    10 s? Stops as soon as omega reverses: with a constant moment no later swing gets further."""
    screen = master.Slave(fmu_file(fmu), "screen", start_values(spec))
    refs = screen.refs(["phi", "omega"])
    screen.fmu.setReal(screen.refs(["M"]), [sense * moment])
    beta = float(spec.get("params", {}).get("beta", np.radians(15.0)))
    n = int(round(10.0 / STEP))
    moved = False
    ok = False
    for k in range(n):
        screen.step(k * STEP, STEP)
        phi, omega = screen.get(refs)
        # the unbalance hangs at phi + beta = -pi/2; the top is -3pi/2 (negative sense) or +pi/2
        if (sense < 0 and phi + beta <= -1.5 * np.pi) or (sense > 0 and phi + beta >= 0.5 * np.pi):
            ok = True
            break
        if sense * omega > 1e-4:
            moved = True
        elif moved:
            break  # reversed, or held by the constant resistance M_r: it gets no further
    screen.close()
    return ok


def half_turn_case(spec, fmu):
    """The minimal constant moment for the first half-turn, by bisection to `tol` N·m."""
    m_n = float(spec["m_n"])
    sense = float(dict(DEFAULT_DRIVE, **spec.get("drive", {}))["sense"])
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
        sense = float(dict(DEFAULT_DRIVE, **spec.get("drive", {}))["sense"])
        return half_turn_trial(fmu, spec, float(spec["moment"]), sense)
    raise ValueError(kind)
