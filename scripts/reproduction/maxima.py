"""What sets the start-up maxima: the start-up and coasting maxima of x, y, alpha (Tables 1–2)
at four cases when one parameter moves alone over a stated range, each maximum's own scatter
from a small ensemble of perturbed starts, and which parameters make alpha's start-up maximum
grow with the feed.

Every case is a transient of scripts/repro_cases.py (the motor FMU's Kloss drive, its
communication steps, master.run). Member i of an ensemble switches the supply on at
`t_on` = i ms and has the feed's friction coefficient `mu` larger by i·1e-4 of itself: from rest
a later switch-on alone shifts the run-up in time (it moves only the communication grid), so
the feed's motion is perturbed too.

    .venv/bin/python -m scripts.reproduction.maxima [--workers 2] [--out out/maxima.json]
"""

import argparse
import contextlib
import json
import math
import shutil
import statistics
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCRIPTS = ROOT / "scripts"
if str(SCRIPTS) not in sys.path:
    sys.path.insert(0, str(SCRIPTS))

import master  # noqa: E402
import paper_data as paper  # noqa: E402
import repro_cases as rc  # noqa: E402

FMUS = (ROOT / "target" / "fmu" / "SuspendedScreen.fmu", ROOT / "target" / "fmu" / "InductionMotor.fmu")
CASES = [(11.0, 0.001), (11.0, 0.3), (20.0, 0.001), (20.0, 0.3)]
T_OFF = 15.0
ENSEMBLE = (0, 1, 2, 3, 4)  # the members of the defaults' ensemble
MOVED_ENSEMBLE = (0, 2)  # and of each moved parameter's
T_ON = 1e-3  # member i switches on at i·T_ON
MU_STEP = 1e-4  # and has mu·(1 + i·MU_STEP)
MAXIMA = ("x_start", "y_start", "alpha_start", "x_coast", "y_coast", "alpha_coast")
QUANTITIES = MAXIMA + ("t_coast",)
# Table 1–2 column of each quantity (paper_data.TRANSIENT: start-up triple, coasting quadruple)
PAPER_INDEX = {q: (0 if q.endswith("start") else 1, i % 3 if i < 6 else 3) for i, q in enumerate(QUANTITIES)}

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
    ("beta", "10°–20° (below atan μ = 21.8°)",
     [{"params": {"beta": math.radians(10.0)}}, {"params": {"beta": math.radians(20.0)}}]),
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


def spec(m_n, feed, member, move=None):
    """One transient: the case, its ensemble member and a move (None: the defaults)."""
    return {"kind": "startup", "m_n": m_n, "feed": feed, "member": member, "t_off": T_OFF, **(move or {})}


def plan(ensemble=ENSEMBLE, moved_ensemble=MOVED_ENSEMBLE, moves=MOVES):
    """Every transient the section needs."""
    specs = [spec(m, f, t) for m, f in CASES for t in ensemble]
    for _, _, ends in moves:
        specs += [spec(m, f, t, move) for move in ends for m, f in CASES for t in moved_ensemble]
    return specs


def run_case(case, fmus=FMUS):
    """A transient of `case` (see `spec`): the maxima of Tables 1–2, the coasting time and the
    steady amplitudes before the switch-off.
    master.run through repro_cases' start values and grid, with the drive's `t_on` and
    factors on its defaults, which repro_cases.cosimulate does not set."""
    screen_fmu, motor_fmu = (rc.fmu_file(f) for f in fmus)
    member, t_off = int(case["member"]), float(case["t_off"])
    t_on = member * T_ON
    start = dict(rc.start_values(case, screen_fmu), t_since=t_off)
    start["mu"] = start.get("mu", rc.default(screen_fmu, "mu")) * (1.0 + member * MU_STEP)
    screen = master.Slave(screen_fmu, "screen", start)
    drive = {"drive_model": rc.KLOSS, "t_on": t_on, "t_off": t_off}
    drive.update((k, rc.default(motor_fmu, k) * f) for k, f in case.get("drive_scale", {}).items())
    drive.update(case.get("drive", {}))
    motor = master.Slave(motor_fmu, "motor", drive)
    points = master.grid(t_off + 120.0, rc.STEP, rc.FINE_STEP, (0.0, t_on, t_off), rc.FINE_FOR)
    try:
        record = master.run(screen, motor, t_off + 120.0, rc.STEP, derivatives=True, points=points,
                            stop_when_reversed_after=t_off)
    finally:
        screen.close()
        motor.close()
    names, arr = record.names, record.array()
    at_off, end = rc.row_at(arr, t_off), arr[-1]
    # the steady amplitudes over the 2 s before the switch-off
    out = {"t_coast": float(end[0] - t_off), "A_x": float(at_off[names.index("A_x")]),
           "A_y": float(at_off[names.index("A_y")])}
    for q in ("x", "y", "alpha"):
        out[f"{q}_start"] = float(at_off[names.index(f"{q}_max")])
        out[f"{q}_coast"] = float(end[names.index(f"{q}_max_since")])
    return out


@contextlib.contextmanager
def private_fmus(fmus=FMUS):
    """Copies of the FMUs for the runs: the originals may be rebuilt meanwhile."""
    tmp = Path(tempfile.mkdtemp(prefix="maxima-"))
    try:
        copies = tuple(tmp / f.name for f in fmus)
        for f, copy in zip(fmus, copies):
            shutil.copy(f, copy)
        yield copies
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def key(case):
    return json.dumps(case, sort_keys=True)


def run_all(specs, workers=2, fmus=FMUS, known=None):
    """Results by `key`, on at most `workers` processes; those in `known` are not run again."""
    known = dict(known or {})
    todo = list({key(s): s for s in specs if key(s) not in known}.values())
    with ProcessPoolExecutor(max_workers=workers) as pool:
        known.update(zip(map(key, todo), pool.map(run_case, todo, [fmus] * len(todo), chunksize=1)))
    return known


def stats(results, m_n, feed, ts, move=None):
    """Mean and standard deviation of each quantity over the switch-on times `ts`."""
    rs = [results[key(spec(m_n, feed, t, move))] for t in ts]
    return {q: (statistics.fmean(r[q] for r in rs), statistics.pstdev(r[q] for r in rs)) for q in QUANTITIES}


def paper_value(m_n, feed, q):
    table, column = PAPER_INDEX[q]
    return paper.TRANSIENT[m_n][feed][table][column]


def analyse(results, ensemble=ENSEMBLE, moved_ensemble=MOVED_ENSEMBLE, moves=MOVES):
    """The defaults' ensemble by case and each move's relative change of each quantity."""
    base = {(m, f): stats(results, m, f, ensemble) for m, f in CASES}
    changes = []
    for name, span, ends in moves:
        rel = []
        for move in ends:
            row = {}
            for m, f in CASES:
                moved = stats(results, m, f, moved_ensemble, move)
                row[(m, f)] = {q: moved[q][0] / base[(m, f)][q][0] - 1.0 for q in QUANTITIES}
            rel.append(row)
        changes.append((name, span, rel))
    return {"base": base, "changes": changes}


def growth(base_or_moved, m_n):
    """alpha's start-up maximum at 30 % feed over that at 0 %."""
    return base_or_moved[(m_n, 0.3)]["alpha_start"] / base_or_moved[(m_n, 0.001)]["alpha_start"]


def alpha_growth(a):
    """alpha_start(30 %) / alpha_start(0 %) by unbalance: the defaults' and each move's end."""
    base = {c: {q: v[0] for q, v in s.items()} for c, s in a["base"].items()}
    rows = []
    for name, span, rel in a["changes"]:
        ends = []
        for row in rel:
            moved = {c: {q: base[c][q] * (1.0 + row[c][q]) for q in QUANTITIES} for c in CASES}
            ends.append({m: growth(moved, m) for m in paper.UNBALANCES})
        rows.append((name, span, ends))
    return {m: growth(base, m) for m in paper.UNBALANCES}, rows


def strongest(a, quantity, n=3):
    """The `n` parameters that move `quantity` most (largest |change| over the cases and ends)."""
    moves = [(max(abs(end[c][quantity]) for end in rel for c in CASES), name) for name, _, rel in a["changes"]]
    return sorted(moves, reverse=True)[:n]


def growers(a, gain=1.25):
    """The parameters at one end of whose range alpha's start-up maximum grows with the feed by
    `gain` times more than with the defaults, at both unbalances."""
    base, rows = alpha_growth(a)
    return [(name, span, ends) for name, span, ends in rows
            if any(all(end[m] >= gain * base[m] for m in paper.UNBALANCES) for end in ends)]


def findings(a):
    """The section's conclusions, from the tables."""
    heads = {"x_start": "x", "y_start": "y", "alpha_start": "α"}
    scatter = max(sd / mean for s in a["base"].values() for q, (mean, sd) in s.items() if q in heads)
    out = [f"- The start-up maxima are not chaotic: over the perturbed starts they scatter by at most "
           f"{100 * scatter:.1f} % (the coasting maxima up to "
           f"{100 * max(sd / mean for s in a['base'].values() for q, (mean, sd) in s.items() if 'coast' in q):.1f} %)."
           " A start from rest is the same run-up whenever it begins, and a tiny change of the feed's friction "
           "does not grow through it; what moves the maxima is the machine."]
    for q, label in heads.items():
        top = ", ".join(f"`{name}` (up to {100 * x:.0f} %)" for x, name in strongest(a, q))
        out.append(f"- {label}'s start-up maximum moves most with {top}.")
    grow = growers(a)
    base, _ = alpha_growth(a)
    if grow:
        out.append("- alpha's start-up maximum grows with the feed (30 % over 0 %, defaults "
                   + " and ".join(f"{base[m]:.2f}" for m in paper.UNBALANCES) + ") by a quarter more at one end of "
                   + "; ".join(f"`{name}` ({span}: " + ", ".join(
                       "/".join(f"{end[m]:.2f}" for m in paper.UNBALANCES) for end in ends) + ")"
                       for name, span, ends in grow)
                   + ". With the feed symmetric about c_o (`d0` = 0, R = 0) the columns' contact forces "
                   "cancel in the moment about c_o as long as the feed moves with the sieve, and the feed adds "
                   "rotary inertia and the impacts' losses to the rocking: alpha falls with the feed. Off c_o "
                   "(`d0` ≠ 0) the feed's weight and its impacts on the sieve act on the lever `d0`, so they "
                   "rock the body in proportion to the feed's mass. A restitution R > 0 makes the impacts "
                   "rebound: the columns at ±d land at different instants and their impulses no longer cancel "
                   "about c_o.")
    return out


def nearest(a, within=0.25):
    """Each maximum more than `within` off the paper with the defaults, with the single move of
    a parameter the paper does not give that brings it nearest to the paper."""
    out = []
    for c in CASES:
        for q in MAXIMA:
            ref, base = paper_value(*c, q), a["base"][c][q][0]
            if abs(base / ref - 1.0) <= within:
                continue
            best = min(((abs(base * (1.0 + end[c][q]) / ref - 1.0), base * (1.0 + end[c][q]) / ref - 1.0, name, i)
                        for name, _, rel in a["changes"] if name not in GIVEN for i, end in enumerate(rel)))
            out.append((c, q, base / ref - 1.0, best[1], best[2], ("low", "high")[best[3]]))
    return out


def fmt_pct(x):
    return f"{100 * x:+.0f} %"


def section(a, timing=None):
    """The Markdown of the section."""
    heads = ["x start", "y start", "α start", "x coast", "y coast", "α coast", "T coast"]
    out = ["## What sets the start-up maxima", ""]
    out.append(
        "Four cases (11 kg and 20 kg, 0 % and 30 % feed) run as the transients above (Kloss drive, supply off "
        f"at {T_OFF:g} s), each with one parameter moved alone to either end of a range a designer would "
        "consider. The scatter of each maximum itself comes from a small ensemble of perturbed starts: member "
        f"i switches on at `t_on` = i ms with `mu` larger by i·{MU_STEP:g} of itself, members "
        + ", ".join(map(str, ENSEMBLE)) + " for the defaults, " + ", ".join(map(str, MOVED_ENSEMBLE))
        + " for each move (their mean). `.venv/bin/python -m scripts.reproduction.maxima`"
        + (f" ({timing})" if timing else "")
        + "."
    )
    out += [""] + findings(a)
    out += ["", "The defaults, mean ± standard deviation over the ensemble, against the paper (mm, mrad, s):", ""]
    out.append("| case | " + " | ".join(heads) + " |")
    out.append("|---" * (len(heads) + 1) + "|")
    for m, f in CASES:
        cells = []
        for q in QUANTITIES:
            mean, sd = a["base"][(m, f)][q]
            scale = 1.0 if q == "t_coast" else 1e3
            cells.append(f"{scale * mean:.3g} ± {scale * sd:.2g} ({scale * paper_value(m, f, q):.3g})")
        out.append(f"| {m:.0f} kg / {100 * f:.0f} % | " + " | ".join(cells) + " |")
    out += ["", "Relative scatter (standard deviation over mean) of the defaults' ensemble: a change smaller than "
            "this is noise.", ""]
    out.append("| case | " + " | ".join(heads) + " |")
    out.append("|---" * (len(heads) + 1) + "|")
    for m, f in CASES:
        cells = [f"{100 * sd / mean:.1f} %" for mean, sd in (a["base"][(m, f)][q] for q in QUANTITIES)]
        out.append(f"| {m:.0f} kg / {100 * f:.0f} % | " + " | ".join(cells) + " |")
    out += ["", "Change of each quantity's ensemble mean when one parameter moves to the low / high end of its range "
            "(parameters the paper gives are marked *given*):", ""]
    out.append("| parameter | range | case | " + " | ".join(heads) + " |")
    out.append("|---" * (len(heads) + 3) + "|")
    for name, span, rel in a["changes"]:
        label = f"{name} (given)" if name in GIVEN else name
        for m, f in CASES:
            cells = [f"{fmt_pct(rel[0][(m, f)][q])} / {fmt_pct(rel[1][(m, f)][q])}" for q in QUANTITIES]
            out.append(f"| {label} | {span} | {m:.0f}/{100 * f:.0f} % | " + " | ".join(cells) + " |")
    out += ["", "The maxima more than 25 % off the paper with the defaults, and the nearest one move of a parameter "
            "the paper does not give brings each:", "",
            "| case | maximum | defaults | nearest | by |", "|---|---|---|---|---|"]
    for (m, f), q, base, best, name, end in nearest(a):
        out.append(f"| {m:.0f} kg / {100 * f:.0f} % | {q} | {fmt_pct(base)} | {fmt_pct(best)} | {name} ({end}) |")
    base_growth, rows = alpha_growth(a)
    paper_growth = {m: paper_value(m, 0.3, "alpha_start") / paper_value(m, 0.001, "alpha_start")
                    for m in paper.UNBALANCES}
    out += ["", "alpha's start-up maximum at 30 % feed over that at 0 % (the paper: "
            + ", ".join(f"{paper_growth[m]:.2f} at {m:.0f} kg" for m in paper.UNBALANCES)
            + "; the defaults: "
            + ", ".join(f"{base_growth[m]:.2f} at {m:.0f} kg" for m in paper.UNBALANCES)
            + "), at the low / high end of each range:", ""]
    out.append("| parameter | " + " | ".join(f"{m:.0f} kg" for m in paper.UNBALANCES) + " |")
    out.append("|---" * (len(paper.UNBALANCES) + 1) + "|")
    for name, _, ends in rows:
        out.append(f"| {name} | " + " | ".join(f"{ends[0][m]:.2f} / {ends[1][m]:.2f}" for m in paper.UNBALANCES) + " |")
    return "\n".join(out) + "\n"


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--out", type=Path, default=ROOT / "out" / "maxima.json", help="the results, for the fit")
    p.add_argument("--markdown", type=Path, default=ROOT / "out" / "maxima.md", help="the section's Markdown")
    p.add_argument("--reuse", action="store_true", help="run only the cases missing from --out (same FMUs!)")
    return p.parse_args(argv)


def main(argv=None):
    args = parse(argv)
    clock = time.perf_counter()
    specs = plan()
    known = json.loads(args.out.read_text()) if args.reuse and args.out.exists() else {}
    with private_fmus() as fmus:
        results = run_all(specs, args.workers, fmus, known)
    ran = len(results) - len(known)
    timing = f"{ran} transients on {args.workers} worker processes in {time.perf_counter() - clock:.0f} s"
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(results))
    args.markdown.write_text(section(analyse(results), timing))
    print(f"wrote {args.markdown} and {args.out}: {timing}", file=sys.stderr)


if __name__ == "__main__":
    main()
