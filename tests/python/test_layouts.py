"""Physics of the feed layouts (docs/model.md, "Layouts"), through the FMUs that
`scripts/build-fmus --layout CxL` writes to target/fmu (a missing one fails the test with the
command that builds it):

- one column of one element (1 × 1) with a tiny plastic feed against the theory of a particle on
  a vibrating surface: where the feed takes off and lands over the steady window, and the regime
  of its flights, against an independent solution of the hop on the fitted sieve motion and the
  regime boundaries of the throw number Γ (`k_p`);
- the rest state of several layouts: the sieve carries the feed's normal weight; an even profile
  is the default 4 × 4's rest state (and that of the reference result packaged before profiles
  existed); an uneven profile pitches the body as the moment balance of the ropes says;
- a state of one layout refused by another, naming both;
- feed shares that do not sum to 1 refused when initialization ends, naming the sum; a negative
  share refused as it is set (below its range), naming it."""

import csv
import ctypes
import math
from dataclasses import replace

import numpy as np
import pytest
from conftest import built
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, defaultCallbacks, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy

from screen_fmu import master
from screen_fmu.pair import open_pair
from screen_fmu.paths import FMU_DIR, ROOT
from screen_fmu.reproduction.cosim import case_of
from screen_fmu.reproduction.plan import transient_spec
from screen_fmu.slave import Slave, start_values


def layout_fmu(layout):
    """The path of the FMU of `layout` ("CxL"; "4x4" is the default SuspendedScreen.fmu)."""
    if layout == "4x4":
        return built("SuspendedScreen")
    path = FMU_DIR / f"SuspendedScreen_{layout}.fmu"
    assert path.exists(), f"{path} is missing: run scripts/build-fmus --layout {layout}"
    return str(path)


# ---------------------------------------------------------------------------------------------
# A single column against the theory of a particle on a vibrating surface

STEADY_FROM = 10.0  # s: the steady window of docs/model.md starts here
WINDOW = 0.6  # s of fine samples, about ten periods
FINE = 1e-4  # s: the communication step over the window
HARMONICS = 4  # of the vibrator speed, fitted to the sieve's normal motion
DRIFT = 6  # degree of the polynomial that takes the slow rope-pendulum mode
# The regimes of a plastic particle on a sinusoidally vibrating surface by the throw number Γ:
# (lowest Γ, highest Γ, flights per period, rest between flights, in words).
REGIMES = [
    (0.0, math.sqrt(1 + math.pi**2), 1.0, True, "one flight per period with a rest"),
    (math.sqrt(1 + math.pi**2), 3.72, 1.0, False, "a flight every period without rest"),
    (4.62, math.sqrt(1 + 4 * math.pi**2), 0.5, True, "one flight over two periods"),
]


def regime(gamma):
    return next((r for r in REGIMES if r[0] <= gamma < r[1]), None)


def hop_record(m_n):
    """The 1 × 1 screen with 0.1 % plastic feed (R = 0) on the reproduction's Kloss drive from
    rest to the steady window, then every FINE over WINDOW seconds: its Record and the screen's
    parameters."""
    screen_fmu, motor_fmu = layout_fmu("1x1"), built("InductionMotor")
    defaults = (start_values(screen_fmu), start_values(motor_fmu))
    spec = transient_spec(m_n, 0.001, 15.0, {"params": {"R": 0.0}})
    case = replace(case_of(spec, defaults, STEADY_FROM + WINDOW, 15.0), fmu=screen_fmu, motor_fmu=motor_fmu)
    with open_pair(case) as pair:
        coarse = pair.points(replace(case, stop=STEADY_FROM))
        points = np.concatenate([coarse, STEADY_FROM + FINE * np.arange(1, round(WINDOW / FINE) + 1)])
        extra = ["y_sieve1", "y_11", "F_sieve"]
        record = master.Cosimulation(pair.screen, pair.motor, points, derivatives=True, extra=extra).go()
        return record, pair.screen_parameters


class SieveFit:
    """The sieve's normal motion over a stretch of samples by least squares: a polynomial of
    degree DRIFT in time (the slow suspension modes left from the start-up: the rope pendulum,
    the body's bounce and pitch, 3–30 rad/s) plus HARMONICS harmonics of the mean vibrator
    speed; its position, rate and acceleration at any time of the stretch."""

    def __init__(self, t, y, omega):
        self.tc, self.half, self.omega = 0.5 * (t[0] + t[-1]), 0.5 * (t[-1] - t[0]), float(omega)
        self.coef, *_ = np.linalg.lstsq(self.basis(t, 0), y, rcond=None)
        self.residual = float(np.sqrt(np.mean((self.basis(t, 0) @ self.coef - y) ** 2)))
        self.amplitude = float(np.hypot(self.coef[DRIFT + 1], self.coef[DRIFT + 2]))  # first harmonic

    def basis(self, t, order):
        """The fitted functions' `order`-th derivatives at the times `t`, one column each."""
        t = np.atleast_1d(np.asarray(t, dtype=float)) - self.tc
        u = t / self.half
        cols = []
        for p in range(DRIFT + 1):
            c = math.perm(p, order) / self.half**order if p >= order else 0.0
            cols.append(c * u ** max(p - order, 0))
        for k in range(1, HARMONICS + 1):
            w = k * self.omega
            # d^n/dt^n cos(wt) = w^n cos(wt + n·pi/2), and sin likewise
            cols.append(w**order * np.cos(w * t + order * math.pi / 2))
            cols.append(w**order * np.sin(w * t + order * math.pi / 2))
        return np.column_stack(cols)

    def __call__(self, t, order=0):
        return float((self.basis(t, order) @ self.coef)[0])


def bisect(f, a, b, tol=1e-12):
    """A root of `f` in [a, b], where f changes sign."""
    fa = f(a)
    assert fa * f(b) <= 0, "no sign change"
    while b - a > tol:
        m = 0.5 * (a + b)
        if (f(m) > 0) == (fa > 0):
            a, fa = m, f(m)
        else:
            b = m
    return 0.5 * (a + b)


def first_root(f, a, b, h):
    """The first time after `a` (up to `b`) where `f` changes sign, scanned every `h`, or None."""
    fa, t = f(a), a
    while t < b:
        n = min(t + h, b)
        if fa * f(n) <= 0:
            return bisect(f, t, n)
        t = n
    return None


def hop_theory(fit, start, end, g_n, sink=0.0):
    """The hops of a plastic particle resting on the fitted sieve at `start`: it leaves where the
    sieve's acceleration first falls to −g_n, flies ballistically and lands where its height
    meets the sieve's again, at once leaving again if the sieve still falls faster than −g_n.
    Its (takeoff, landing) times up to `end`. With `sink`, the first flight starts that far
    below the sieve (a held contact's penetration) and lands when it is back at the sieve's
    height after rising above it."""
    period = 2 * math.pi / fit.omega
    h = period / 2000
    hops, t = [], start
    while True:
        lift = fit(t, 2) + g_n
        takeoff = t if lift < 0 else first_root(lambda s: fit(s, 2) + g_n, t, end, h)
        if takeoff is None:
            return hops
        y0, v0 = fit(takeoff) - sink, fit(takeoff, 1)

        def gap(s, takeoff=takeoff, y0=y0, v0=v0):
            # the particle's height over the sieve
            return y0 + v0 * (s - takeoff) - 0.5 * g_n * (s - takeoff) ** 2 - fit(s)

        landing = first_root(gap, takeoff + h, end, h)
        if sink and landing is not None:
            landing = first_root(gap, landing + h, end, h)
        if landing is None:
            return hops
        hops.append((takeoff, landing))
        t, sink = landing, 0.0


def fmu_hops(t, f_sieve, d):
    """The feed's flights in the FMU's samples: takeoff where the sieve's load F_sieve falls to
    zero (extrapolated linearly from the two samples before it: a held contact's reaction is
    smooth), landing where the penetration d = y_sieve1 − y_11 comes back to zero (interpolated).
    The (takeoff, landing) pairs of the complete flights."""
    hops, takeoff = [], None
    for k in range(1, len(t) - 1):
        if f_sieve[k] > 0 and f_sieve[k + 1] <= 0 and k > 1:
            slope = (f_sieve[k] - f_sieve[k - 1]) / (t[k] - t[k - 1])
            takeoff = t[k] - f_sieve[k] / slope if slope < 0 else t[k]
            takeoff = min(max(takeoff, t[k]), t[k + 1])
        if takeoff is not None and d[k] < 0 <= d[k + 1]:
            hops.append((takeoff, t[k] + (t[k + 1] - t[k]) * (-d[k]) / (d[k + 1] - d[k])))
            takeoff = None
    return hops


def sinusoid_flight(gamma):
    """The closed form of an ideal sinusoid s = A·sin θ at the throw number Γ: the takeoff phase
    θ0 = asin(1/Γ) and the flight's length in periods, the first root Δ > 0 of
    sin θ0 + cos θ0·Δ − Δ²/(2Γ) − sin(θ0 + Δ) = 0."""
    th0 = math.asin(1 / gamma)

    def gap(x):
        return math.sin(th0) + math.cos(th0) * x - x * x / (2 * gamma) - math.sin(th0 + x)

    return th0 / (2 * math.pi), first_root(gap, 1e-3, 8 * math.pi, 1e-3) / (2 * math.pi)


HOP_TABLE = []


@pytest.mark.parametrize("m_n", [11.0, 20.0])
def test_single_column_hops_as_a_particle_on_a_vibrating_surface(m_n):
    """Each flight of the FMU's feed against the hop of a plastic particle resting on the sieve
    from the FMU's landing before it, on the sieve's motion fitted from a quarter period before
    that landing to a quarter period after the flight's: takeoff and landing within 1 % of a
    period; then the regime the flights show against the one the fitted Γ predicts."""
    record, p = hop_record(m_n)
    sel = record.column("t") >= STEADY_FROM - 1e-12
    t, ys, y11, fs, phi = (record.column(n)[sel] for n in ("t", "y_sieve1", "y_11", "F_sieve", "phi"))
    omega = abs(np.polyfit(t, phi, 1)[0])
    period = 2 * math.pi / omega
    g_n = p["g"] * math.cos(p["beta"])
    fmu = fmu_hops(t, fs, ys - y11)
    assert len(fmu) >= 4, fmu
    rows = []
    for before, (takeoff, landing) in zip(fmu[:-1], fmu[1:]):
        near = (t >= before[1] - period / 4) & (t <= landing + period / 4)
        fit = SieveFit(t[near], ys[near], omega)
        assert fit.residual < 3e-4 * fit.amplitude, (fit.residual, fit.amplitude)
        theory = hop_theory(fit, before[1], landing + period / 4, g_n)
        assert theory, "the particle does not leave the fitted sieve"
        assert abs(takeoff - theory[0][0]) < 0.01 * period, ("takeoff", takeoff, theory[0], period)
        assert abs(landing - theory[0][1]) < 0.01 * period, ("landing", landing, theory[0], period)
        # the FMU's contact holds the penetration of its last (plastic) impact: from there the
        # hop lands closer still
        k = int(np.searchsorted(t, takeoff)) - 1
        sunk = hop_theory(fit, before[1], landing + period / 4, g_n, sink=ys[k] - y11[k])
        assert abs(landing - sunk[0][1]) < 1e-3 * period, ("landing from the penetration", landing, sunk[0], period)
        rows.append((fit, (takeoff, landing), theory[0], sunk[0][1]))
    gamma = float(np.mean([fit.amplitude for fit, *_ in rows])) * omega**2 / g_n

    # the regime: flights per period, and rests (contact longer than 1 % of a period) between them
    per_period = (len(fmu) - 1) / ((fmu[-1][0] - fmu[0][0]) / period)
    rests = [b[0] - a[1] > 0.01 * period for a, b in zip(fmu[:-1], fmu[1:])]
    expected = regime(gamma)
    assert expected is not None, f"Γ = {gamma:.3f} lies outside the regimes this test knows"
    _, _, flights, rest, words = expected
    print(f"\nm_n = {m_n:g} kg: Γ = {gamma:.3f} at the fitted amplitude: {words}; {per_period:.3f} flights per period")
    assert abs(per_period - flights) < 0.02, (per_period, words)
    assert all(rests) if rest else not any(rests), (rests, words)

    # the flight table's row: phases in periods from the upward zero of the fitted first
    # harmonic (a·cos + b·sin = A·sin(ω(t − zero))) of the first flight's fit; the FMU, the
    # hop on the fitted motion and the ideal sinusoid's closed form at the fitted Γ
    fit, (to_f, la_f), (to_t, la_t), la_s = rows[0]
    zero = fit.tc - math.atan2(fit.coef[DRIFT + 1], fit.coef[DRIFT + 2]) / omega

    def phase(s):
        return ((s - zero) / period) % 1.0

    th0, flight = sinusoid_flight(gamma)
    HOP_TABLE.append(
        f"| {m_n:g} | {gamma:.3f} | {words} | {per_period:.3f} | {phase(to_f):.4f} | {phase(to_t):.4f} | {th0:.4f} "
        f"| {phase(la_f):.4f} | {phase(la_t):.4f} | {phase(la_s):.4f} | {(la_f - to_f) / period:.4f} "
        f"| {(la_t - to_t) / period:.4f} | {flight:.4f} |"
    )
    print(
        "| m_n kg | Γ fitted | regime | flights per period | takeoff phase FMU | hop on the fit | sinusoid "
        "| landing phase FMU | hop on the fit | hop from the penetration | flight periods FMU | hop on the fit "
        "| sinusoid |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    print("\n".join(HOP_TABLE))


# ---------------------------------------------------------------------------------------------
# The rest state of the layouts

REST = ["x", "y", "alpha", "phi", "S1", "S2", "F_sieve"]


def rest(layout, start=None):
    """The rest state of `layout` with the start values `start`: every Real output and local at
    t = 0 after initialization, by name, and the screen's parameters."""
    path = layout_fmu(layout)
    slave = Slave(path, f"rest {layout}", start or {})
    try:
        md = read_model_description(path)
        names = [v.name for v in md.modelVariables if v.type == "Real" and v.causality in ("output", "local")]
        values = dict(zip(names, slave.get(slave.refs(names))))
    finally:
        slave.close()
    return values, {**start_values(path), **(start or {})}


@pytest.mark.parametrize("layout", ["1x1", "3x2", "8x4", "4x4"])
@pytest.mark.parametrize("feed", [0.001, 0.2, 0.4])
def test_the_sieve_carries_the_feeds_normal_weight(layout, feed):
    values, p = rest(layout, {"feed_ratio": feed})
    weight = feed * p["m_o"] * p["g"] * math.cos(p["beta"])
    assert abs(values["F_sieve"] - weight) <= 1e-10 * weight, (values["F_sieve"], weight)


def reference_rest():
    """The first row of the reference result the 4 × 4 FMU has carried since before feed
    profiles existed (docs/fmu/SuspendedScreen_ref.csv: the default experiment from rest)."""
    with open(ROOT / "docs" / "fmu" / "SuspendedScreen_ref.csv", newline="") as f:
        row = next(csv.DictReader(f))
    return {k: float(v) for k, v in row.items() if k != "time"}


def test_an_even_profile_is_the_default_rest_state():
    default, _ = rest("4x4")
    even, _ = rest("4x4", {f"feed_share{j}": 0.25 for j in range(1, 5)})
    reference = reference_rest()
    assert set(reference) <= set(default)
    for name, value in reference.items():
        assert abs(default[name] - value) <= 1e-12, (name, default[name], value)
    for name, value in default.items():
        assert abs(even[name] - value) <= 1e-12, (name, even[name], value)


def rope_force(q, p):
    """The ropes' generalized force on (x, y, alpha) at rest, as docs/model.md writes eq. 6–11
    (both ropes on their loading branch): Σ_i S_i·n_i."""
    x, y, alpha = q
    b = p["beta"]
    s0 = (p["m_o"] + p["m_n"]) * p["g"] / (2 * p["k"])
    u = x + alpha * p["h"]
    out = np.zeros(3)
    for sign, length in ((1.0, p["l1"]), (-1.0, p["l2"])):
        v = y + sign * alpha * p["a"]
        delta = (u * math.cos(b) + v * math.sin(b)) / length
        f = -v * math.cos(b) + u * math.sin(b) + length * delta**2 / 2
        tension = p["k"] * (s0 + f)
        s_x, s_y = -tension * (math.sin(b) + delta * math.cos(b)), tension * (math.cos(b) - delta * math.sin(b))
        out += (s_x, s_y, p["h"] * s_x + sign * p["a"] * s_y)
    return out


def jacobian(fun, q, eps=1e-8):
    return np.column_stack([(fun(q + eps * e) - fun(q - eps * e)) / (2 * eps) for e in np.eye(len(q))])


def columns(p, c):
    """The levers p_j of the C columns (docs/model.md, "Frames, coordinates and state")."""
    if "d1" in p:  # the 4 × 4
        return [p["d0"] - p["d2"], p["d0"] - p["d1"], p["d0"] + p["d1"], p["d0"] + p["d2"]]
    return [p["d0"] + (j + 0.5 - 0.5 * c) * p["riddle_length"] / c for j in range(c)]


def pitched_rest(q_even, shares, p):
    """The body's rest (x, y, alpha) under a feed profile from its rest under the even one: the
    feed presses the sieve with F0_j = share_j·m_f·g·cos β at the levers p_j (the generalized
    force −Σ_j F0_j·(0, 1, p_j) on the body); the profile changes only its moment, by
    −m_f·g·cos β·Σ_j (share_j − 1/C)·p_j, while the body's and the unbalance's weights and the
    feed's pull along the riddle stay as they are, so the ropes take the change:
    rope_force(q) = rope_force(q_even) + that moment's opposite. Solved by Newton's method; also
    the linearized step K⁻¹·Δ with K the ropes' stiffness at the even rest."""
    c = len(shares)
    levers = columns(p, c)
    weight = p["feed_ratio"] * p["m_o"] * p["g"] * math.cos(p["beta"])
    moment = -weight * sum((s - 1.0 / c) * lever for s, lever in zip(shares, levers))
    target = rope_force(q_even, p) - np.array([0.0, 0.0, moment])

    def residual(q):
        return rope_force(q, p) - target

    linear = q_even - np.linalg.solve(jacobian(residual, q_even), residual(q_even))
    q = linear.copy()
    for _ in range(20):
        q = q - np.linalg.solve(jacobian(residual, q), residual(q))
    assert np.all(np.abs(residual(q)) < 1e-9), residual(q)
    return q, linear


@pytest.mark.parametrize("shares", [(0.1, 0.2, 0.3, 0.4), (0.4, 0.3, 0.2, 0.1)])
def test_an_uneven_profile_pitches_the_body_as_the_moment_balance_says(shares):
    even, p = rest("4x4")
    uneven, _ = rest("4x4", {f"feed_share{j}": s for j, s in enumerate(shares, 1)})
    q_even = np.array([even["x"], even["y"], even["alpha"]])
    q, linear = pitched_rest(q_even, shares, p)
    found = np.array([uneven["x"], uneven["y"], uneven["alpha"]])
    print(
        f"\nfeed shares {shares}: alpha at rest {found[2]:.9e} rad (even {q_even[2]:.9e}); the moment balance "
        f"{q[2]:.9e}, linearized {linear[2]:.9e}"
    )
    # the pitch is a thousandth of a radian: the balance agrees to rounding and Newton's residual
    # of the FMU (1e-14 m/s²), the linearized step to its second-order error
    assert abs(found[2] - q_even[2]) > 1e-4
    assert np.all(np.abs(found - q) < 1e-10), (found, q)
    assert abs(found[2] - linear[2]) < 1e-2 * abs(found[2] - q_even[2])
    # the profile moves only the feed's centre: an even profile with the same centre rests alike
    centre = sum(s * lever for s, lever in zip(shares, columns(p, 4)))
    moved, _ = rest("4x4", {"d0": centre})
    for name in ("x", "y", "alpha", "S1", "S2", "F_sieve"):
        assert abs(moved[name] - uneven[name]) <= 1e-12 * max(1.0, abs(uneven[name])), name


# ---------------------------------------------------------------------------------------------
# What a layout refuses


class Logged:
    """An FMU2Slave instance whose log messages are kept (`messages`)."""

    def __init__(self, path, name):
        md = read_model_description(path)
        self.unzipped = extract(path)
        self.messages = []
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )

        def log(_env, _name, _status, _category, message):
            self.messages.append(message.decode())

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = defaultCallbacks.allocateMemory
        self.callbacks.freeMemory = defaultCallbacks.freeMemory
        addLoggerProxy(ctypes.byref(self.callbacks))
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=True)
        self.fmu.setupExperiment(startTime=0.0)

    def close(self):
        self.fmu.freeInstance()


def test_a_state_of_another_layout_is_refused_naming_both():
    wide = Logged(layout_fmu("8x4"), "wide")
    default = Logged(layout_fmu("4x4"), "default")
    try:
        for instance in (wide, default):
            instance.fmu.enterInitializationMode()
            instance.fmu.exitInitializationMode()
        wide.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
        state = wide.fmu.getFMUstate()
        data = wide.fmu.serializeFMUstate(state)
        wide.fmu.freeFMUstate(state)
        with pytest.raises(Exception, match="fmi2DeSerializeFMUstate"):
            default.fmu.deSerializeFMUstate(data)
        said = " ".join(default.messages)
        assert "SuspendedScreen_8x4" in said and "SuspendedScreen" in said.replace("SuspendedScreen_8x4", ""), said
        # and its own layout's state is taken
        own = default.fmu.serializeFMUstate(default.fmu.getFMUstate())
        default.fmu.freeFMUstate(default.fmu.deSerializeFMUstate(own))
    finally:
        wide.close()
        default.close()


def test_feed_shares_that_do_not_sum_to_one_are_refused_when_initialization_ends():
    instance = Logged(layout_fmu("4x4"), "shares")
    try:
        instance.fmu.setReal([instance.vr[f"feed_share{j}"] for j in range(1, 5)], [0.3] * 4)
        instance.fmu.enterInitializationMode()
        with pytest.raises(Exception, match="fmi2ExitInitializationMode"):
            instance.fmu.exitInitializationMode()
        assert any("feed_share = 1.2 is the sum of the feed shares" in m for m in instance.messages), instance.messages
    finally:
        instance.close()


def test_a_negative_feed_share_is_refused_as_it_is_set():
    """A negative share is outside the variable's range [0, 1]: refused as it is set, naming it,
    and the instance keeps its share (after fmi2Error FMI 2.0 leaves it to be reset or freed)."""
    instance = Logged(layout_fmu("4x4"), "negative")
    try:
        vr = instance.vr["feed_share1"]
        with pytest.raises(Exception, match="fmi2SetReal"):
            instance.fmu.setReal([vr], [-0.1])
        assert any("feed_share1 = -0.1 is outside its range" in m for m in instance.messages), instance.messages
        assert instance.fmu.getReal([vr]) == [0.25]
    finally:
        instance.close()
