"""The kinds of case the reproduction runs, each a pure function of a `Task` (a `case.Case` made
of a report's `plan.Spec`, `task_of`) and the FMUs (paths, or their bytes on a remote cluster),
run on Dask workers by `run_tasks`, a group of `tasks` each. The steady and transient cases are
co-simulations (`cosim`); a half-turn trial is a constant moment and no drive FMU, looked at
every communication step (a task's `look`).
Only the feed's flights (and the column figures' traces) are read from samples, taken every
fine step over the steady window. The figures are `summary.Summary`'s."""

import math
from dataclasses import asdict, dataclass, replace

import numpy as np

from screen_fmu import master, slave
from screen_fmu.case import Case
from screen_fmu.pair import open_pair
from screen_fmu.reproduction.cosim import STEPS, case_of, cosimulate, drive_sense, fmu_file
from screen_fmu.slave import Slave, start_values
from screen_fmu.summary import PHASES, WINDOW, Steady, Summary, row_at

# the steady window [10, 12] s (WINDOW before STEADY_END), sampled every fine step for the
# feed's load on the sieve
STEADY_END = 12.0
STEADY_FINE = tuple(STEADY_END - WINDOW + 0.5 * k for k in range(4))
# a half-turn trial's time to lift the unbalance over the top, s
HALF_TURN_TIME = 10.0
# how long a transient may coast after its switch-off before it is cut short
COASTING = 120.0


def column_outputs(screen_fmu):
    """The feed elements' normal displacements (layer by layer from the sieve up) and the
    sieve's under each column, of the FMU's layout: sampled only for the column figures' traces."""
    layout = slave.layout(screen_fmu)
    return layout.elements() + layout.sieve()


@dataclass(frozen=True)
class SteadyResult(Steady):
    """A steady case (a row of the steady table): the measures over [10, 12] s, those of each
    later 2-s window (`windows`, the first of them that one), the regularity of the feed's
    flights (`stroke_measures`) and, for the column figures, the trace of the last 0.3 s with
    the rest state of each traced output."""

    windows: tuple = ()
    d1: float = math.nan
    d2: float = math.nan
    flight_share: float = math.nan
    trace: dict | None = None
    trace_rest: dict | None = None


@dataclass(frozen=True)
class TransientResult:
    """A transient case (one switch-off time of a row of Tables 1–2): the steady amplitudes
    before the switch-off, the start-up maxima read there, the coasting maxima and the coasting
    time to rest; for the speed figures, the trace of omega."""

    A_x: float
    A_y: float
    x_start_up: float
    y_start_up: float
    alpha_start_up: float
    x_coasting: float
    y_coasting: float
    alpha_coasting: float
    coasting_time: float | None
    trace: dict | None = None


@dataclass(frozen=True)
class HalfTurnResult:
    """The first half-turn's minimal moment (a cell of Table 3): the smallest moment found to
    lift the unbalance over the top, the largest found not to, N·m, and the trials it took."""

    M_min: float
    M_fail: float
    trials: int


def steady_case(task):
    """Steady state (docs/model.md): 12 s from rest, measured over [10, 12] s; the run goes on to
    the case's stop so that the later 2-s windows give the window-to-window scatter."""
    case = task.case
    columns = column_outputs(case.screen_path()) if task.trace else []
    record = cosimulate(case, extra=["F_sieve"] + columns)
    names, arr = record.names, record.array()
    t = arr[:, 0]
    parameters = case.screen_parameters()
    ends = np.arange(STEADY_END, case.stop + 1e-9, WINDOW)
    windows = tuple(Steady.at(record, row_at(record, end), parameters) for end in ends)
    sel = (t >= STEADY_END - WINDOW - 1e-9) & (t <= STEADY_END + 1e-9)
    traced = {}
    if task.trace:
        keep = (t >= STEADY_END - 0.3) & (t <= STEADY_END + 1e-9)
        traced["trace"] = {
            n: arr[keep, names.index(n)].tolist() for n in ("t", "x", "y", "alpha", "phi", "F_sieve", *columns)
        }
        traced["trace_rest"] = {n: float(arr[0, names.index(n)]) for n in columns}
    return SteadyResult(**asdict(windows[0]), windows=windows, **stroke_measures(arr[sel], names), **traced)


def stroke_measures(arr, names):
    """How regular the feed's flights are, from the feed's load on the sieve F_sieve: its
    waveform resampled on a grid of vibrator phase for each complete revolution; d1 (d2) is
    the mean difference between a revolution's waveform and the next (next but one), relative
    to the waveform's mean magnitude. A single-stroke motion repeats every revolution (d1
    small); a double-stroke one every two (d2 < d1). Also: the share of time the sieve carries
    less than a tenth of the feed's mean load (the feed mostly in flight)."""
    phi, f = arr[:, names.index("phi")], arr[:, names.index("F_sieve")]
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


def transient_case(task):
    """Start-up from rest, supply off at t_off, coasting to the first reversal of omega; the
    start-up maxima as the screen reads them at t_off, the coasting maxima at the end, and the
    steady amplitudes over the 2 s before t_off."""
    return transient_cases([task])[0]


def start_up(spec):
    """What a transient's start-up depends on: its spec but the switch-off time and the trace."""
    return replace(spec, t_off=None, trace=False)


def transient_cases(tasks):
    """Transients of one start-up (`start_up`) from one run: the co-simulation switched off
    last goes from rest, and at the communication point before each earlier switch-off it is
    saved, switched off there (the motor's t_off and the screen's t_since are tunable), run to
    the end of its coasting and taken back. Each run has the communication points it has on its
    own (`Pair.points`; `Cosimulation.reschedule` checks those run so far), so a case gives
    bit for bit what it gives alone. The results in the order of `tasks`."""
    t_offs = sorted({t.case.t_off for t in tasks})
    last = next(t.case for t in tasks if t.case.t_off == t_offs[-1])
    assert all(replace(t.case, supply=last.supply, stop=last.stop) == last for t in tasks), "one start-up"
    records = {}
    with open_pair(last) as pair:
        run = pair.cosimulation()
        for t_off in t_offs[:-1]:
            run.go(until=int(np.searchsorted(run.points, t_off)) - 1)
            saved = run.save()
            earlier = replace(last, supply=replace(last.supply, t_off=t_off), stop=t_off + COASTING)
            run.reschedule(pair.points(earlier))
            pair.screen.set("t_since", t_off)
            pair.motor.set("t_off", t_off)
            records[t_off] = run.go(stop_when_reversed_after=t_off)
            run.restore(saved)
            run.free(saved)
        records[t_offs[-1]] = run.go(stop_when_reversed_after=t_offs[-1])
    parameters = last.screen_parameters()
    return [transient_result(t, records[t.case.t_off], parameters) for t in tasks]


def transient_result(task, record, parameters):
    """A transient's figures (`transient_case`) from its record and the screen's parameters."""
    s = Summary.of(record, task.case.t_off, parameters)
    maxima = {f"{q}_{phase}": v for phase in PHASES for q, v in asdict(getattr(s, phase)).items()}
    trace = {"t": record.column("t").tolist(), "omega": record.column("omega").tolist()} if task.trace else None
    return TransientResult(s.steady.A_x, s.steady.A_y, **maxima, coasting_time=s.coasting_time, trace=trace)


def half_turn_trial(task, moment, sense):
    """Does a constant moment (of the drive's sense) lift the unbalance over the top within
    10 s? Stops as soon as omega reverses (or the constant resistance M_r holds the rotor):
    with a constant moment no later swing gets further. Looked at every task.look (default
    STEPS.step): Table 3's moments are the same at 1 ms (docs/performance.md)."""
    case = task.case
    screen = Slave(case.screen_path(), "screen", case.machine.values())
    beta = case.screen_parameters()["beta"]

    def over_the_top(row):
        # the unbalance hangs at phi + beta = -pi/2; the top is -3pi/2 (negative sense) or +pi/2
        phi = row["phi"] + beta
        return phi <= -1.5 * np.pi if sense < 0 else phi >= 0.5 * np.pi

    moved = []

    def decided(row):
        # once moving, the swing ends when omega falls to (about) zero: reversed, or held by M_r
        # (then the held bearing keeps omega at zero)
        if over_the_top(row):
            return True
        if sense * row["omega"] > 1e-4:
            moved.append(True)
            return False
        return bool(moved)

    try:
        # a constant moment couples nothing: the step only sets how often the outcome is looked
        # at (a rotor held by M_r stays held, so a late look changes nothing)
        record = master.run(screen, lambda t, omega: sense * moment, HALF_TURN_TIME, task.look, stop_when=decided)
    finally:
        screen.close()
    return bool(over_the_top({"phi": record.rows[-1][record.names.index("phi")]}))


def half_turn_case(task):
    """The minimal constant moment for the first half-turn, by bisection to `tol` N·m."""
    case = task.case
    p, sense = case.screen_parameters(), drive_sense(case)
    weight = p["m_n"] * p["g"] * p["e"]  # the unbalance's static moment arm times its weight
    lo, hi = 0.6 * weight, 0.85 * weight + 3.0 * float(case.machine.parameters.get("M_r", 0.0)) + 0.5
    trials = 0
    assert not half_turn_trial(task, lo, sense), "lower bracket lifts the unbalance"
    assert half_turn_trial(task, hi, sense), "upper bracket does not lift the unbalance"
    trials += 2
    while hi - lo > task.tol:
        mid = 0.5 * (lo + hi)
        trials += 1
        if half_turn_trial(task, mid, sense):
            hi = mid
        else:
            lo = mid
    return HalfTurnResult(float(hi), float(lo), trials)


def half_turn_trial_case(task):
    return half_turn_trial(task, task.moment, drive_sense(task.case))


@dataclass(frozen=True)
class Task:
    """One case of the reproduction as a worker runs it: its kind (a key of KINDS), its
    `case.Case` (the FMUs the worker's own files) and the options of its kind: the traces
    kept for the figures, a trial's moment and a half-turn's tolerance (N·m), how often a
    half-turn trial is looked at (s)."""

    kind: str
    case: Case
    trace: bool = False
    moment: float | None = None
    tol: float = 0.01
    look: float = STEPS.step


def task_of(spec, defaults):
    """The `Task` of a `plan.Spec` (the report's vocabulary: the paper's case m_n, feed and its
    modification), with the FMUs' start values `defaults` (screen, motor) for its factors."""
    if spec.kind == "steady":
        case = case_of(spec, defaults, float(spec.stop or STEADY_END), fine_from=STEADY_FINE)
    elif spec.kind == "transient":
        case = case_of(spec, defaults, float(spec.t_off) + COASTING, float(spec.t_off))
    else:
        case = case_of(spec, defaults, HALF_TURN_TIME)
    return Task(spec.kind, case, spec.trace, moment=None if spec.moment is None else float(spec.moment))


def defaults(screen_fmu, motor_fmu):
    """The FMUs' start values (screen, motor) by name, as plain dicts (paths or bytes)."""
    return tuple(dict(start_values(fmu_file(f))) for f in (screen_fmu, motor_fmu))


KINDS = {
    "steady": steady_case,
    "transient": transient_case,
    "half_turn": half_turn_case,
    "half_turn_trial": half_turn_trial_case,
}


def tasks(specs):
    """The specs in tasks of one worker each: transients of one start-up together
    (`transient_cases`), every other case alone; in the order of the specs."""
    groups = {}
    for i, s in enumerate(specs):
        groups.setdefault(start_up(s) if s.kind == "transient" else i, []).append(s)
    return list(groups.values())


def run_task(spec, fmu):
    """The result of one spec on the FMUs `fmu` (paths), run here."""
    return run_tasks([task_of(spec, defaults(*fmu))], fmu)[0]


def run_tasks(tasks, fmu):
    """The results of one worker's tasks (a group of `tasks`, as `Task`s), in their order, on the
    FMUs `fmu` (the worker's paths, or their bytes)."""
    paths = [fmu_file(f) for f in fmu]
    tasks = [replace(t, case=replace(t.case, fmu=paths[0], motor_fmu=paths[1])) for t in tasks]
    if tasks[0].kind == "transient":
        return transient_cases(tasks)
    return [KINDS[t.kind](t) for t in tasks]
