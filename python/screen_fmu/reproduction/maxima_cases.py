"""The cases of the section "What sets the start-up maxima" (`maxima`): the four cases, the
moves of one parameter at a time and the ensemble members; each quantity is named as its
column of data/paper.csv (`paper.value`).

Every case is a transient of the section "Transient resonance" switched off at T_OFF. Member i
of an ensemble switches the supply on at `t_on` = i ms and has the feed's friction coefficient
`mu` larger by i·1e-4 of itself: from rest a later switch-on alone shifts the run-up in time (it
moves only the communication grid), so the feed's motion is perturbed too. Member 0 is the
transient section's own case."""

import math
import statistics

from screen_fmu.reproduction.plan import T_OFF, key, merged, transient_spec
from screen_fmu.reproduction.transient import QUANTITIES as TRANSIENT_QUANTITIES

CASES = [(11.0, 0.001), (11.0, 0.3), (20.0, 0.001), (20.0, 0.3)]
ENSEMBLE = (0, 1, 2, 3, 4)  # the members of the defaults' ensemble
MOVED_ENSEMBLE = (0, 2)  # and of each moved parameter's
T_ON = 1e-3  # member i switches on at i·T_ON
MU_STEP = 1e-4  # and has mu·(1 + i·MU_STEP)
MAXIMA = ("x_start", "y_start", "alpha_start", "x_coast", "y_coast", "alpha_coast")
QUANTITIES = MAXIMA + ("t_coast",)
STEADY = ("A_x", "A_y")  # the steady amplitudes before the switch-off
# each quantity's field in a transient case's result (`cases.TransientResult`)
RESULT = dict(zip(QUANTITIES, TRANSIENT_QUANTITIES)) | {q: q for q in STEADY}

# One parameter at a time: its name, the range a designer would consider, and the two moves at
# its ends. A move is screen parameters ("params"), factors on the screen's defaults ("scale")
# or on the motor FMU's ("drive_scale").
MOVES = [
    ("d1", "0.15–0.45 m (±50 %)", [{"params": {"d1": 0.15}}, {"params": {"d1": 0.45}}]),
    ("d2", "0.6–1.2 m (1.2 m: the riddle's end)", [{"params": {"d2": 0.6}}, {"params": {"d2": 1.2}}]),
    ("w", "0.05–0.3 m", [{"params": {"w": 0.05}}, {"params": {"w": 0.3}}]),
    ("d0", "−0.3–+0.3 m (+: the feed towards the feed end)", [{"params": {"d0": -0.3}}, {"params": {"d0": 0.3}}]),
    ("J_rotor", "×0.5–×2", [{"scale": {"J_rotor": 0.5}}, {"scale": {"J_rotor": 2.0}}]),
    ("c", "×0.5–×1.5", [{"scale": {"c": 0.5}}, {"scale": {"c": 1.5}}]),
    ("psi", "0.05–0.2", [{"params": {"psi": 0.05}}, {"params": {"psi": 0.2}}]),
    (
        "beta",
        "10°–20° (below atan μ = 21.8°)",
        [{"params": {"beta": math.radians(10.0)}}, {"params": {"beta": math.radians(20.0)}}],
    ),
    ("M_k", "×0.7–×1.3", [{"drive_scale": {"M_k": 0.7}}, {"drive_scale": {"M_k": 1.3}}]),
    ("s_k", "×0.7–×1.3", [{"drive_scale": {"s_k": 0.7}}, {"drive_scale": {"s_k": 1.3}}]),
    ("mu", "0.3–0.6 (tan β = 0.27 below)", [{"params": {"mu": 0.3}}, {"params": {"mu": 0.6}}]),
    ("R", "0.25 and 0.5 (the given 0 is the default)", [{"params": {"R": 0.25}}, {"params": {"R": 0.5}}]),
    ("k0, k1", "×0.3–×3 together", [{"scale": {"k0": 0.3, "k1": 0.3}}, {"scale": {"k0": 3.0, "k1": 3.0}}]),
    ("h", "0–0.1 m", [{"params": {"h": 0.0}}, {"params": {"h": 0.1}}]),
    ("a", "0.6–1.0 m", [{"params": {"a": 0.6}}, {"params": {"a": 1.0}}]),
    ("H_o", "0.05–0.15 m (±50 %)", [{"params": {"H_o": 0.05}}, {"params": {"H_o": 0.15}}]),
]
GIVEN = {"mu", "R", "k0, k1", "h", "a", "H_o"}  # the paper gives these
# the reduced run's tiny version: one unbalance, one move
REDUCED = {"cases": CASES[:2], "ensemble": (0, 1), "moved": (0,), "moves": MOVES[3:4]}
FULL = {"cases": CASES, "ensemble": ENSEMBLE, "moved": MOVED_ENSEMBLE, "moves": MOVES}


def member(i):
    """The perturbation of ensemble member i (none for member 0)."""
    return {"drive": {"t_on": i * T_ON}, "scale": {"mu": 1.0 + i * MU_STEP}} if i else {}


def spec(m_n, feed, i, move=None):
    """One transient: the case, its ensemble member and a move (None: the defaults)."""
    return transient_spec(m_n, feed, T_OFF, merged(member(i), move or {}))


def stats(results, m_n, feed, members, move=None, quantities=QUANTITIES):
    """Mean and standard deviation of each quantity over the ensemble `members`."""
    rs = [results[key(spec(m_n, feed, i, move))] for i in members]
    return {
        q: (statistics.fmean(getattr(r, RESULT[q]) for r in rs), statistics.pstdev(getattr(r, RESULT[q]) for r in rs))
        for q in quantities
    }


def spread(results, m_n, feed, members, move=None):
    """The range (largest less smallest) of each quantity over the ensemble `members`."""
    rs = [results[key(spec(m_n, feed, i, move))] for i in members]
    return {q: max(getattr(r, RESULT[q]) for r in rs) - min(getattr(r, RESULT[q]) for r in rs) for q in QUANTITIES}


def unit(q):
    """The report's unit of a quantity over SI: mm and mrad, the coasting time in s."""
    return 1.0 if q == "t_coast" else 1e3
