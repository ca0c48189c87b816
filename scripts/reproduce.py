"""Reproduces the paper through the SuspendedScreen FMU (fmpy, the InductionMotor FMU's Kloss
drive in the loop, on scripts/master.py): its
ten steady cases, Tables 1-3, its conclusions 1-7, a sensitivity study of the parameters the
paper does not give and a least-squares calibration of a few of them. The cases run in
parallel on Dask (a local cluster of processes unless --scheduler names one), with a progress
bar; results are cached per case (keyed by the case and the FMUs' hashes) under out/.
Writes docs/paper-reproduction.md and its figures in docs/figures/.

    .venv/bin/python scripts/reproduce.py [--workers 2] [--scheduler ADDRESS] [--no-cache]
                                          [--reduced] [--doc PATH] [--figures DIR]
                                          [--fmu PATH] [--motor-fmu PATH]
"""

import argparse
import hashlib
import json
import math
import os
import pickle
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

SCRIPTS = Path(__file__).resolve().parent
ROOT = SCRIPTS.parent
if str(SCRIPTS) not in sys.path:
    sys.path.insert(0, str(SCRIPTS))

import paper_data as paper  # noqa: E402
import repro_cases as rc  # noqa: E402

FMU = ROOT / "target" / "fmu" / "SuspendedScreen.fmu"
MOTOR_FMU = ROOT / "target" / "fmu" / "InductionMotor.fmu"
T_OFFS = [14.25, 14.5, 14.75, 15.0, 15.25, 15.5, 15.75]  # the ensemble of switch-off times
SENS_T_OFFS = [14.75, 15.25]  # the (smaller) ensemble of the sensitivity runs
SPEED_FEEDS = (0.001, 0.4)  # vibrator speed figures: 0 % and 40 % feed
COLUMN_FEEDS = (0.1, 0.4)  # steady column figures: a light and a heavy feed
STEADY_STOP = 20.0  # steady runs go on past 12 s for the window-to-window scatter
BETA0 = math.radians(15.0)
C0 = 2.3e-4
PSI0 = 0.1
P_COLUMNS = (-0.9, -0.3, 0.3, 0.9)  # p_j = (-d2, -d1, d1, d2) of docs/model.md, defaults

# --- the plan ------------------------------------------------------------------------------


def steady_spec(m_n, feed, stop=STEADY_STOP, mod=None, trace=False):
    s = {"kind": "steady", "m_n": m_n, "feed": feed, "stop": stop, **(mod or {})}
    if trace:
        s["trace"] = True
    return s


def transient_spec(m_n, feed, t_off, mod=None, trace=False):
    s = {"kind": "transient", "m_n": m_n, "feed": feed, "t_off": t_off, **(mod or {})}
    if trace:
        s["trace"] = True
    return s


def half_turn_spec(m_n, feed, resistance, mod=None):
    mod = json.loads(json.dumps(mod or {}))
    params = dict(mod.pop("params", {}))
    if resistance:
        params["M_r"] = rc.MR_INCREASED[m_n]
    s = {"kind": "half_turn", "m_n": m_n, "feed": feed, **mod}
    if params:
        s["params"] = params
    return s


def main_specs(reduced):
    if reduced:
        return {
            "steady": [steady_spec(11.0, 0.001, stop=12.0), steady_spec(11.0, 0.4, stop=12.0)],
            "transient": [transient_spec(11.0, 0.4, 15.0)],
            "half_turn": [half_turn_spec(11.0, 0.4, True)],
        }
    specs = {"steady": [], "transient": [], "half_turn": []}
    for m_n in paper.UNBALANCES:
        for feed in paper.FEEDS:
            specs["steady"].append(steady_spec(m_n, feed, trace=feed in COLUMN_FEEDS))
            for t_off in T_OFFS:
                specs["transient"].append(transient_spec(m_n, feed, t_off, trace=(t_off == 15.0 and feed in SPEED_FEEDS)))
            for resistance in (False, True):
                specs["half_turn"].append(half_turn_spec(m_n, feed, resistance))
    return specs


# The parameters docs/model.md had to choose, each moved both ways (the drive sense: reversed).
PERTURBATIONS = [
    ("beta", "beta = 13°", {"params": {"beta": math.radians(13.0)}}),
    ("beta", "beta = 17°", {"params": {"beta": math.radians(17.0)}}),
    ("psi", "psi = 0.05", {"params": {"psi": 0.05}}),
    ("psi", "psi = 0.15", {"params": {"psi": 0.15}}),
    ("c", "c × 0.7", {"params": {"c": 0.7 * C0}}),
    ("c", "c × 1.3", {"params": {"c": 1.3 * C0}}),
    ("J_rotor", "J_rotor × 0.8", {"scale": {"J_rotor": 0.8}}),
    ("J_rotor", "J_rotor × 1.2", {"scale": {"J_rotor": 1.2}}),
    ("M_k", "M_k × 0.8", {"drive": {"m_k": 0.8 * 60.0}}),
    ("M_k", "M_k × 1.2", {"drive": {"m_k": 1.2 * 60.0}}),
    ("s_k", "s_k × 0.8", {"drive": {"s_k": 0.8 * 0.25}}),
    ("s_k", "s_k × 1.2", {"drive": {"s_k": 1.2 * 0.25}}),
    ("sense", "positive drive sense", {"drive": {"sense": 1}}),
]
HEAD_STEADY = [(11.0, 0.001), (11.0, 0.3), (20.0, 0.001), (20.0, 0.3)]
HEAD_COAST = [(11.0, 0.001), (11.0, 0.4), (20.0, 0.001), (20.0, 0.4)]


def headline_specs(mod):
    specs = [steady_spec(m, f, stop=12.0, mod=mod) for m, f in HEAD_STEADY]
    specs += [transient_spec(m, f, t, mod=mod) for m, f in HEAD_COAST for t in SENS_T_OFFS]
    if "drive" not in mod or "sense" in mod.get("drive", {}):  # M_k, s_k do not enter a constant moment
        specs.append(half_turn_spec(11.0, 0.001, False, mod=mod))
    return specs


def headline(results, mod):
    """The headline numbers of one parameter set (None where not run)."""
    out = {}
    for m, f in HEAD_STEADY:
        r = results.get(key(steady_spec(m, f, stop=12.0, mod=mod)))
        tag = f"{m:.0f}/{f:g}"
        out[f"A_x {tag}"] = r and r["A_x"]
        out[f"A_y {tag}"] = r and r["A_y"]
        if f > 0.01:
            out[f"v {tag}"] = r and r["v_transport"]
    for m, f in HEAD_COAST:
        rs = [results.get(key(transient_spec(m, f, t, mod=mod))) for t in SENS_T_OFFS]
        out[f"T {m:.0f}/{f:g}"] = float(np.mean([r["coasting_time"] for r in rs])) if all(rs) else None
    r = results.get(key(half_turn_spec(11.0, 0.001, False, mod=mod)))
    out["M½ 11/0.001"] = r and r["M_min"]
    return out


def paper_headline():
    out = {}
    for m, f in HEAD_STEADY:
        ax, ay, v = paper.STEADY[(m, f)]
        tag = f"{m:.0f}/{f:g}"
        out[f"A_x {tag}"], out[f"A_y {tag}"] = ax, ay
        if v is not None:
            out[f"v {tag}"] = v
    for m, f in HEAD_COAST:
        out[f"T {m:.0f}/{f:g}"] = paper.TRANSIENT[m][f][1][3]
    return out


# --- execution on Dask, with a cache --------------------------------------------------------


def key(spec):
    return json.dumps(spec, sort_keys=True)


class Runner:
    """Runs specs on a Dask client, each at most once, cached on disk by case and FMU hashes."""

    def __init__(self, client, fmu_ref, fmu_sha, cache_dir, use_cache):
        self.client, self.fmu_ref, self.fmu_sha = client, fmu_ref, fmu_sha
        self.cache_dir, self.use_cache = cache_dir, use_cache
        self.results = {}
        self.ran = 0
        self.cached = 0

    def _path(self, k):
        return self.cache_dir / (hashlib.sha256((self.fmu_sha + k).encode()).hexdigest()[:24] + ".pkl")

    def run(self, specs, desc):
        from distributed import as_completed
        from tqdm import tqdm

        todo = []
        seen = set()
        for s in specs:
            k = key(s)
            if k in self.results or k in seen:
                continue
            seen.add(k)
            path = self._path(k)
            if self.use_cache and path.exists():
                with open(path, "rb") as f:
                    self.results[k] = pickle.load(f)
                self.cached += 1
            else:
                todo.append(s)
        cost = {"transient": 0, "half_turn": 1, "half_turn_trial": 2, "steady": 3}
        todo.sort(key=lambda s: cost[s["kind"]])  # long tasks first
        with tqdm(total=len(todo), desc=desc, unit="case", file=sys.stderr, disable=not todo) as bar:
            futures = {}
            for s in todo:
                futures[self.client.submit(rc.run_task, s, self.fmu_ref, pure=False)] = s
            for fut in as_completed(futures):
                s = futures[fut]
                r = fut.result()
                k = key(s)
                self.results[k] = r
                self.ran += 1
                self.cache_dir.mkdir(parents=True, exist_ok=True)
                with open(self._path(k), "wb") as f:
                    pickle.dump(r, f)
                bar.update(1)
        return self.results


def make_client(args, fmu_copies):
    from distributed import Client, LocalCluster

    if args.scheduler:
        client = Client(args.scheduler)
        for name in ("master.py", "measure.py", "repro_cases.py"):
            client.upload_file(str(SCRIPTS / name))
        fmu_ref = tuple(client.scatter([f.read_bytes() for f in fmu_copies], broadcast=True))
        return client, None, fmu_ref
    os.environ["PYTHONPATH"] = os.pathsep.join([str(SCRIPTS), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    cluster = LocalCluster(
        n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=40
    )
    return Client(cluster), cluster, tuple(str(f) for f in fmu_copies)


# --- analysis -------------------------------------------------------------------------------


def rel(model, ref):
    return (model - ref) / ref


def pct(x, digits=1):
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{100 * x:+.{digits}f} %"


def steady_result(res, m, f, reduced):
    return res.get(key(steady_spec(m, f, stop=12.0 if reduced else STEADY_STOP, trace=(not reduced and f in COLUMN_FEEDS))))


def transient_ensemble(res, m, f, reduced):
    offs = [15.0] if reduced else T_OFFS
    rs = [res.get(key(transient_spec(m, f, t, trace=(not reduced and t == 15.0 and f in SPEED_FEEDS)))) for t in offs]
    rs = [r for r in rs if r]
    if not rs:
        return None
    out = {}
    for q in ("x_start_up", "y_start_up", "alpha_start_up", "x_coasting", "y_coasting", "alpha_coasting", "coasting_time"):
        v = np.array([r[q] for r in rs])
        out[q] = {"mean": float(v.mean()), "std": float(v.std(ddof=1)) if len(v) > 1 else 0.0,
                  "min": float(v.min()), "max": float(v.max()), "n": len(v)}
    out["trace"] = next((r["trace"] for r in rs if "trace" in r), None)
    return out


def half_turn_result(res, m, f, resistance):
    r = res.get(key(half_turn_spec(m, f, resistance)))
    return r and r["M_min"]


def analyse(res, reduced):
    """Every number of the report and the verdicts on the conclusions."""
    a = {"steady": {}, "transient": {}, "half_turn": {}}
    for m in paper.UNBALANCES:
        for f in paper.FEEDS:
            s = steady_result(res, m, f, reduced)
            if s:
                a["steady"][(m, f)] = s
            t = transient_ensemble(res, m, f, reduced)
            if t:
                a["transient"][(m, f)] = t
            for resistance in (False, True):
                h = half_turn_result(res, m, f, resistance)
                if h is not None:
                    a["half_turn"][(m, f, resistance)] = h
    a["conclusions"] = conclusions(a, res)
    return a


def conclusions(a, res):
    """For each of conclusions 1-7: (verdict, text, checks) where checks are the ordering
    statements the numbers of this run can decide (None when the run has not the cases)."""
    st, tr, ht = a["steady"], a["transient"], a["half_turn"]
    c = {}

    # 1: amplitudes usually higher in coasting than in start-up, with or without feed
    pairs = [(m, f, q) for (m, f) in tr for q in ("x", "y", "alpha")]
    higher = [(m, f, q) for (m, f, q) in pairs if tr[(m, f)][f"{q}_coasting"]["mean"] > tr[(m, f)][f"{q}_start_up"]["mean"]]
    paper_pairs = [(m, f, i) for m in paper.UNBALANCES for f in paper.FEEDS for i in range(3)]
    paper_higher = [p for p in paper_pairs if paper.TRANSIENT[p[0]][p[1]][1][p[2]] > paper.TRANSIENT[p[0]][p[1]][0][p[2]]]
    fed = [p for p in pairs if p[1] > 0.01]
    fed_higher = [p for p in higher if p[1] > 0.01]
    ok1 = bool(pairs) and len(higher) >= 2 / 3 * len(pairs) and (not fed or len(fed_higher) >= 2 / 3 * len(fed))
    lower = ", ".join(f"{q} at {m:.0f} kg/{100 * f:.0f} %" for (m, f, q) in pairs if (m, f, q) not in higher) or "none"
    c[1] = ("yes" if ok1 else "no",
            f"coasting maximum above the start-up maximum in {len(higher)} of {len(pairs)} (case, direction) pairs "
            f"({len(fed_higher)} of {len(fed)} with feed); the paper: {len(paper_higher)} of {len(paper_pairs)}. "
            f"Exceptions: {lower}.",
            {"coasting above start-up in most pairs": ok1 if pairs else None})

    # 2: feed lowers the y maxima of the transient resonance, up to 2x in coasting
    parts, checks2 = [], []
    for m in paper.UNBALANCES:
        if (m, 0.001) in tr and (m, 0.4) in tr:
            y0 = tr[(m, 0.001)]["y_coasting"]["mean"]
            fed_y = {f: tr[(m, f)]["y_coasting"]["mean"] for f in paper.FEEDS[1:] if (m, f) in tr}
            below = all(v < y0 for v in fed_y.values())
            checks2.append(below)
            ratio = y0 / tr[(m, 0.4)]["y_coasting"]["mean"]
            ratio_s = tr[(m, 0.001)]["y_start_up"]["mean"] / tr[(m, 0.4)]["y_start_up"]["mean"]
            pr = paper.TRANSIENT[m][0.001][1][1] / paper.TRANSIENT[m][0.4][1][1]
            prs = paper.TRANSIENT[m][0.001][0][1] / paper.TRANSIENT[m][0.4][0][1]
            parts.append(f"{m:.0f} kg: y_max in coasting falls from {1e3 * y0:.1f} mm (no feed) to "
                         f"{1e3 * tr[(m, 0.4)]['y_coasting']['mean']:.1f} mm at 40 %, a factor {ratio:.2f} (paper {pr:.2f}); "
                         f"every fed case below the unfed one: {'yes' if below else 'no'}; start-up factor {ratio_s:.2f} (paper {prs:.2f})")
    ok2 = bool(checks2) and all(checks2)
    c[2] = ("yes" if ok2 else ("no" if checks2 else "not run"), "; ".join(parts) + ".",
            {"fed coasting y_max below unfed": ok2 if checks2 else None})

    # 3: x and alpha not explicitly influenced; coasting prolonged by the feed
    parts, longer = [], []
    for m in paper.UNBALANCES:
        if (m, 0.001) in tr and (m, 0.4) in tr:
            t0, t4 = tr[(m, 0.001)]["coasting_time"], tr[(m, 0.4)]["coasting_time"]
            spread = max(t0["std"], t4["std"])
            longer.append(t4["mean"] - t0["mean"] > 2 * spread)
            ts = ", ".join(f"{tr[(m, f)]['coasting_time']['mean']:.1f}" for f in paper.FEEDS if (m, f) in tr)
            pts = ", ".join(f"{paper.TRANSIENT[m][f][1][3]:.1f}" for f in paper.FEEDS)
            xs = [tr[(m, f)]["x_coasting"]["mean"] for f in paper.FEEDS if (m, f) in tr]
            als = [tr[(m, f)]["alpha_coasting"]["mean"] for f in paper.FEEDS if (m, f) in tr]
            parts.append(f"{m:.0f} kg: coasting time over feed 0–40 % {ts} s (paper {pts} s; ensemble std up to {spread:.1f} s); "
                         f"x_max in coasting spans {1e3 * min(xs):.1f}–{1e3 * max(xs):.1f} mm, alpha_max "
                         f"{1e3 * min(als):.1f}–{1e3 * max(als):.1f} mrad over the feeds")
    ok3 = bool(longer) and all(longer)
    c[3] = ("yes" if ok3 else ("partly" if any(longer) else ("no" if longer else "not run")), "; ".join(parts) + ".",
            {"40 % coasts longer than 0 % by more than twice the scatter": ok3 if longer else None})

    # 4: feed does not visibly change the first half-turn moment
    parts, flat = [], []
    for m in paper.UNBALANCES:
        for resistance in (False, True):
            vals = [ht[(m, f, resistance)] for f in paper.FEEDS if (m, f, resistance) in ht]
            if len(vals) > 1:
                flat.append(max(vals) - min(vals) <= 0.05)
                parts.append(f"{m:.0f} kg, M_r = {rc.MR_INCREASED[m] if resistance else 0:g} N·m: "
                             f"{min(vals):.2f}–{max(vals):.2f} N·m over the feeds (spread {max(vals) - min(vals):.3f})")
    pair = a.get("half_turn_pair")
    if pair is not None:
        flat.append(pair["ok"])
        parts.append(pair["text"])
    ok4 = bool(flat) and all(flat)
    c[4] = ("yes" if ok4 else ("no" if flat else "not run"), "; ".join(parts) + ". The paper: spread 0.01 N·m.",
            {"half-turn moment independent of the feed (within 0.05 N·m)": ok4 if flat else None})

    # 5: steady amplitudes reduced by the feed, more at throw 3.2 (up to 9 %) than at 5.4 (6 %)
    red = {}
    parts = []
    for m in paper.UNBALANCES:
        if (m, 0.001) in st and (m, 0.4) in st:
            rx = 1 - st[(m, 0.4)]["A_x"] / st[(m, 0.001)]["A_x"]
            ry = 1 - st[(m, 0.4)]["A_y"] / st[(m, 0.001)]["A_y"]
            red[m] = max(rx, ry)
            px = 1 - paper.STEADY[(m, 0.4)][0] / paper.STEADY[(m, 0.001)][0]
            py = 1 - paper.STEADY[(m, 0.4)][1] / paper.STEADY[(m, 0.001)][1]
            parts.append(f"throw {paper.THROW[m]} ({m:.0f} kg): 40 % feed lowers A_x by {100 * rx:.1f} %, A_y by {100 * ry:.1f} % "
                         f"(paper's table: {100 * px:.1f} %, {100 * py:.1f} %)")
    checks5 = {"feed lowers the steady amplitudes": all(v > 0 for v in red.values()) if red else None,
               "lowered more at throw 3.2 than at 5.4": (red[11.0] > red[20.0]) if len(red) == 2 else None}
    decided = [v for v in checks5.values() if v is not None]
    c[5] = ("yes" if decided and all(decided) else ("partly" if any(decided) else ("no" if decided else "not run")),
            "; ".join(parts) + ".", checks5)

    # 6: more feed, steadier flights; single-stroke below throw 3.3, double-stroke above
    parts, trend = [], []
    for m in paper.UNBALANCES:
        ds = [(f, st[(m, f)]) for f in paper.FEEDS[1:] if (m, f) in st]
        if len(ds) >= 2:
            d1s = ", ".join(f"{s['d1']:.2f}" for _, s in ds)
            d2s = ", ".join(f"{s['d2']:.2f}" for _, s in ds)
            kp = ", ".join(f"{s['k_p']:.2f}" for _, s in ds)
            kinds = [stroke_kind(s) for _, s in ds]
            heavy = kinds[-1]
            want = "single-stroke" if m < 15 else "double-stroke"
            regular = min(ds[-1][1]["d1"], ds[-1][1]["d2"]) < min(ds[0][1]["d1"], ds[0][1]["d2"])
            trend.append((m, regular, heavy == want))
            parts.append(f"{m:.0f} kg (k_p {kp} for feed 10–40 %): revolution-to-revolution difference of the sieve "
                         f"load d1 = {d1s}, over two revolutions d2 = {d2s}, i.e. " + ", ".join(
                             f"{100 * f:.0f} % {k}" for (f, _), k in zip(ds, kinds)) +
                         f"; more regular at 40 % than at 10 %: {'yes' if regular else 'no'}")
    if trend:
        ok6 = all(r and k for _, r, k in trend)
        v6 = "yes" if ok6 else ("partly" if any(r or k for _, r, k in trend) else "no")
    else:
        v6 = "not run"
    c[6] = (v6, "; ".join(parts) + ".", {})

    # 7: transport velocity: at 3.2 rises above 0.1 of feed; at 5.4 first rises, then halves
    parts, checks7 = [], {}
    for m in paper.UNBALANCES:
        vs = {f: st[(m, f)]["v_transport"] for f in paper.FEEDS[1:] if (m, f) in st}
        if len(vs) == 4:
            sc = {f: np.ptp([w["v_transport"] for w in st[(m, f)]["windows"]]) for f in vs}
            parts.append(f"{m:.0f} kg: v = " + ", ".join(f"{vs[f]:.3f}" for f in vs) + " m/s for feed 10–40 % (paper "
                         + ", ".join(f"{paper.STEADY[(m, f)][2]:.3f}" for f in vs) + "); window-to-window range "
                         + ", ".join(f"{sc[f]:.3f}" for f in vs))
            ratios = [vs[f] / paper.STEADY[(m, f)][2] for f in vs]
            parts[-1] += f"; model/paper {min(ratios):.2f}–{max(ratios):.2f}"
            if m < 15:
                checks7["3.2: v rises with the feed above 0.1"] = vs[0.4] > vs[0.1] and vs[0.3] > vs[0.1]
            else:
                vmax = max(vs.values())
                checks7["5.4: v first rises (0.1 to 0.2)"] = vs[0.2] > vs[0.1]
                checks7["5.4: v at 40 % falls to about half the maximum (< 0.7 of it)"] = vs[0.4] < 0.7 * vmax
    decided = list(checks7.values())
    c[7] = ("yes" if decided and all(decided) else ("partly" if any(decided) else ("no" if decided else "not run")),
            "; ".join(parts) + ".", checks7)
    return c


def stroke_kind(s):
    """single-stroke: the sieve load repeats every revolution; double-stroke: every two;
    irregular: neither (differences above half the mean load)."""
    if min(s["d1"], s["d2"]) > 0.5:
        return "irregular"
    return "double-stroke" if s["d2"] < 0.7 * s["d1"] else "single-stroke"


# --- calibration ----------------------------------------------------------------------------

CAL_PARAMS = [  # name, perturbation labels (minus, plus), scaled coordinate u(value), bounds in u
    ("beta", ("beta = 13°", "beta = 17°"), "deg", (10.0, 20.0)),
    ("c", ("c × 0.7", "c × 1.3"), "log", (math.log(0.3), math.log(3.0))),
    ("psi", ("psi = 0.05", "psi = 0.15"), "lin", (0.0, 0.4)),
]
SIGMA = {"A": 0.02, "v": 0.15, "T": 0.08}  # relative uncertainty of each kind of target


def u_of(mod):
    p = mod.get("params", {})
    return np.array([math.degrees(p.get("beta", BETA0)), math.log(p.get("c", C0) / C0), p.get("psi", PSI0)])


def mod_of(u):
    return {"params": {"beta": math.radians(float(u[0])), "c": float(C0 * math.exp(u[1])), "psi": float(u[2])}}


TRUST = np.array([1.0, 0.15, 0.03])  # largest step per iterate in (beta [deg], ln c, psi)


def residuals(head, ref, sigma_t=None):
    names = [k for k in ref if k in head and head[k] is not None and not k.startswith("M½")]
    r = np.array([rel(head[k], ref[k]) for k in names])
    w = np.array([1.0 / ((sigma_t or {}).get(k) or SIGMA[k[0]]) for k in names])
    return names, r, w


def coasting_sigma(a):
    """Relative scatter of a coasting time averaged over the sensitivity runs' switch-off
    times: the main ensemble's standard deviation over the mean, over sqrt(len(SENS_T_OFFS))."""
    out = {}
    for m, f in HEAD_COAST:
        e = a["transient"].get((m, f))
        if e:
            ct = e["coasting_time"]
            out[f"T {m:.0f}/{f:g}"] = max(0.03, ct["std"] / ct["mean"] / math.sqrt(len(SENS_T_OFFS)))
    return out


def calibrate(runner, base_head, sens_heads, ref, sigma_t, steps=2):
    """Gauss-Newton in (beta [deg], ln c/c0, psi) on the weighted relative residuals, with the
    Jacobian from the central differences of the sensitivity runs (no extra runs for it), each
    step held within a trust region; `steps` evaluated iterates, a step that raised the cost
    is halved from the best point so far."""
    names, r0, w = residuals(base_head, ref, sigma_t)
    jac = np.zeros((len(names), len(CAL_PARAMS)))
    labels = {lab: (mod, head) for lab, mod, head in sens_heads}
    for j, (_, (lo, hi), _, _) in enumerate(CAL_PARAMS):
        mlo, hlo = labels[lo]
        mhi, hhi = labels[hi]
        du = u_of(mhi)[j] - u_of(mlo)[j]
        jac[:, j] = [(rel(hhi[k], ref[k]) - rel(hlo[k], ref[k])) / du for k in names]
    u0 = u_of({})
    history = [(u0, r0, float(np.sum((w * r0) ** 2)))]
    lo_b = np.array([b[0] for *_, b in CAL_PARAMS])
    hi_b = np.array([b[1] for *_, b in CAL_PARAMS])
    jw = jac * w[:, None]
    a_mat = jw.T @ jw
    a_mat += 1e-3 * np.diag(np.diag(a_mat))  # a little Levenberg damping
    du = None
    for i in range(steps):
        best = min(history, key=lambda h: h[2])
        if du is None or history[-1][2] <= best[2]:
            du = -np.linalg.solve(a_mat, jw.T @ (w * best[1]))
            du *= min(1.0, float(np.min(TRUST / np.maximum(np.abs(du), 1e-12))))
        else:
            du = 0.5 * du  # the last step raised the cost: half of it from the best point
        u = np.clip(best[0] + du, lo_b, hi_b)
        mod = mod_of(u)
        runner.run(headline_specs(mod), f"calibration {i + 1}/{steps}")
        head = headline(runner.results, mod)
        _, r, _ = residuals(head, ref, sigma_t)
        history.append((u, r, float(np.sum((w * r) ** 2))))
    return names, history, sigma_t, jac


# --- figures --------------------------------------------------------------------------------


def figures(a, fig_dir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig_dir.mkdir(parents=True, exist_ok=True)
    made = []
    for m in paper.UNBALANCES:
        traces = [(f, a["transient"].get((m, f))) for f in SPEED_FEEDS]
        if not all(t and t["trace"] for _, t in traces):
            continue
        fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), sharey=True)
        for ax, (f, t) in zip(axes, traces):
            ax.plot(t["trace"]["t"], -np.array(t["trace"]["omega"]), lw=0.7)
            ax.axvline(15.0, color="k", ls="--", lw=0.7)
            ax.set_title(f"feed {100 * f:.0f} % of m_o" if f > 0.01 else "no feed (0.1 % of m_o)")
            ax.set_xlabel("t [s]")
            ax.grid(alpha=0.3)
        axes[0].set_ylabel("vibrator speed −omega [rad/s]")
        fig.suptitle(f"m_n = {m:.0f} kg (throw {paper.THROW[m]}): start-up, steady state, supply off at 15 s, coasting")
        fig.tight_layout()
        name = f"speed-{m:.0f}kg.png"
        fig.savefig(fig_dir / name, dpi=100)
        plt.close(fig)
        made.append(name)
    for m in paper.UNBALANCES:
        for f in COLUMN_FEEDS:
            s = a["steady"].get((m, f))
            if not s or "trace" not in s:
                continue
            tr = s["trace"]
            rest = s.get("trace_rest", {})
            t = np.array(tr["t"])
            turns = abs(tr["phi"][-1] - tr["phi"][0]) / (2 * np.pi)
            fig, axes = plt.subplots(5, 1, figsize=(10, 11), sharex=True)
            for j in range(1, 5):
                ax = axes[j - 1]
                ys = np.array(tr[f"y_sieve{j}"]) - rest.get(f"y_sieve{j}", 0.0)
                for i in range(1, 5):
                    yi = np.array(tr[f"y_{i}{j}"]) - rest.get(f"y_{i}{j}", 0.0)
                    ax.plot(t, 1e3 * yi, lw=0.8, color=f"C{i - 1}", label=f"layer {i}: y_{i}j")
                ax.plot(t, 1e3 * ys, lw=1.4, color="k", ls="--", label="sieve under the column: y_sieve_j")
                ax.set_ylabel(f"column j = {j}\n[mm]")
                ax.grid(alpha=0.3)
            handles, labels = axes[0].get_legend_handles_labels()
            fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.955), ncol=5, fontsize=8, frameon=False)
            axes[4].plot(t, tr["F_sieve"], lw=0.8, color="C3")
            axes[4].set_ylabel("F_sieve [N]")
            axes[4].set_xlabel("t [s]")
            axes[4].grid(alpha=0.3)
            fig.suptitle(f"m_n = {m:.0f} kg, feed {100 * f:.0f} % of m_o, steady state ({turns:.1f} vibrator revolutions "
                         f"before 12 s): normal displacements of the feed elements\nof each column (layer i from the "
                         f"sieve up) against the sieve's under them, each from its rest state; bottom: the feed's load "
                         f"on the sieve", fontsize=9)
            fig.tight_layout(rect=(0, 0, 1, 0.935))
            name = f"columns-{m:.0f}kg-feed{f:g}.png"
            fig.savefig(fig_dir / name, dpi=100)
            plt.close(fig)
            made.append(name)
    return made


# --- the report -----------------------------------------------------------------------------


def fmt(v, digits=4):
    return "–" if v is None else f"{v:.{digits}g}"


def report(a, sens, calib, made, meta):
    L = []
    L.append("# The paper reproduced through the FMU")
    L.append("")
    L.append(f"Generated by `{meta['command']}` in **{meta['wall']:.0f} s** wall time "
             f"({meta['ran']} cases run, {meta['cached']} taken from the cache, {meta['workers']}; "
             f"FMU sha256 {meta['fmu_sha'][0][:12]}, motor FMU {meta['fmu_sha'][1][:12]}). Every number below "
             "comes from that run.")
    L.append("")
    L.append("Each case is a co-simulation of `target/fmu/SuspendedScreen.fmu` through fmpy with the Kloss drive of "
             "docs/model.md in the loop (`target/fmu/InductionMotor.fmu`, drive_model = 1) on `master.run` of "
             f"`scripts/master.py`: communication step {1e3 * rc.STEP:g} ms, {1e3 * rc.FINE_STEP:g} ms for "
             f"{rc.FINE_FOR:g} s after the start and the switch-off, each FMU's input extrapolated with the other's "
             "output derivative, from the loaded machine's rest state. \"No feed\" (0 %) is feed_ratio = 0.001. "
             "The measurements are those of docs/model.md (\"Scenarios and how results are measured\"), read from the "
             "screen's own outputs (A_x, A_y, omega_mean, v_transport_mean, the maxima since the start and since "
             "the switch-off), which it samples every 0.25 ms from its integrator's dense output whatever the "
             f"communication step; the feed's flights from its load on the sieve, sampled every "
             f"{1e3 * rc.FINE_STEP:g} ms over the steady window. Defaults of "
             "docs/model.md throughout (beta = 15°, psi = 0.1, c = 2.3e-4 N·m·s², J_rotor = 0.09 kg·m² (J_cn = 0.123 / 0.15 kg·m²), negative "
             "drive sense); the sensitivity and calibration sections change them only for their own runs.")
    L.append("")
    # steady
    L.append("## Steady state (the paper's Figs. 6–15)")
    L.append("")
    L.append("Kloss drive from rest, measured over 10–12 s. The velocity scatter is the range over the five 2-s "
             "windows ending at 12, 14, …, 20 s of the same run.")
    L.append("")
    L.append("| m_n | feed | A_x paper | A_x model | diff | A_y paper | A_y model | diff | k_p | omega [rad/s] | v paper | v model | v range over windows |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (m, f), s in sorted(a["steady"].items()):
        ax, ay, v = paper.STEADY[(m, f)]
        vw = [w["v_transport"] for w in s["windows"]]
        L.append(f"| {m:.0f} | {f:g} | {ax:.4f} | {s['A_x']:.5f} | {pct(rel(s['A_x'], ax))} | {ay:.4f} | {s['A_y']:.5f} | "
                 f"{pct(rel(s['A_y'], ay))} | {s['k_p']:.2f} | {abs(s['omega']):.2f} | {fmt(v, 3) if v else '–'} | "
                 f"{s['v_transport']:.3f} | {min(vw):.3f} – {max(vw):.3f} |")
    amp = [abs(rel(s[q], paper.STEADY[k][i])) for k, s in a["steady"].items() for i, q in ((0, "A_x"), (1, "A_y"))]
    if amp:
        L.append("")
        L.append(f"Largest amplitude difference: {100 * max(amp):.1f} % (the paper gives two significant digits).")
    L.append("")
    # transients
    L.append("## Transient resonance (Tables 1 and 2)")
    L.append("")
    n_ens = max((t["coasting_time"]["n"] for t in a["transient"].values()), default=0)
    L.append(f"Start-up from rest, supply off, coasting to the first reversal of omega. docs/model.md: the slow end of "
             f"coasting is chaotic, so every transient case runs over an ensemble of {n_ens} switch-off times "
             f"({', '.join(f'{t:g}' for t in (T_OFFS if n_ens > 1 else [15.0]))} s); the table gives the ensemble mean, "
             "its standard deviation (±) and the difference of the mean from the paper. Start-up maxima do not depend "
             "on the switch-off time (± 0).")
    L.append("")
    for m in paper.UNBALANCES:
        rows = [(f, a["transient"][(m, f)]) for f in paper.FEEDS if (m, f) in a["transient"]]
        if not rows:
            continue
        L.append(f"### Table {1 if m < 15 else 2}: m_n = {m:.0f} kg (throw {paper.THROW[m]})")
        L.append("")
        L.append("| feed | phase | x_max paper | x_max model | diff | y_max paper | y_max model | diff | alpha_max paper | alpha_max model | diff | coasting time paper | model | diff |")
        L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        for f, t in rows:
            su, co = paper.TRANSIENT[m][f]
            for phase, ref in (("start-up", su), ("coasting", co)):
                tag = "start_up" if phase == "start-up" else "coasting"
                cells = []
                for i, q in enumerate(("x", "y", "alpha")):
                    e = t[f"{q}_{tag}"]
                    sd = e["std"] if e["std"] > 1e-9 * e["mean"] else 0.0
                    cells += [f"{ref[i]:.4g}", f"{e['mean']:.4g} ± {sd:.2g}", pct(rel(e["mean"], ref[i]))]
                if phase == "coasting":
                    e = t["coasting_time"]
                    cells += [f"{ref[3]:g}", f"{e['mean']:.1f} ± {e['std']:.1f} ({e['min']:.1f}–{e['max']:.1f})", pct(rel(e["mean"], ref[3]))]
                else:
                    cells += ["–", "–", "–"]
                L.append(f"| {100 * f:.0f} % | {phase} | " + " | ".join(cells) + " |")
        L.append("")
    # half turn
    L.append("## First half-turn (Table 3)")
    L.append("")
    L.append("A constant moment in the drive's sense from the rest state; success when phi + beta reaches −3π/2 within "
             "10 s; a trial stops when omega reverses (or the constant resistance holds the rotor). Bisection to "
             "0.01 N·m; the value given is the smallest moment found to succeed. The rigid-base bound of docs/model.md "
             "without resistance is 0.7246·m_n·g·e: 7.82 and 14.22 N·m.")
    L.append("")
    L.append("| feed | 11 kg paper | 11 kg, M_r = 0 | 11 kg, M_r = 0.2 | diff | 20 kg paper | 20 kg, M_r = 0 | 20 kg, M_r = 0.3 | diff |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for f in paper.FEEDS:
        cells = []
        for m in paper.UNBALANCES:
            p = paper.HALF_TURN[m][f]
            h0, h1 = a["half_turn"].get((m, f, False)), a["half_turn"].get((m, f, True))
            cells += [f"{p:.2f}", fmt(h0, 4), fmt(h1, 4), pct(rel(h1, p), 2) if h1 is not None else "–"]
        L.append(f"| {100 * f:.0f} % | " + " | ".join(cells) + " |")
    if a.get("half_turn_pair"):
        L.append("")
        L.append(a["half_turn_pair"]["text"] + ".")
    L.append("")
    # figures
    if made:
        L.append("## Figures")
        L.append("")
        for name in made:
            if name.startswith("speed"):
                L.append(f"Vibrator speed through start-up, steady state and coasting, 0 % and 40 % feed (as the paper's "
                         f"Figs. 4 and 5), switch-off at 15 s: ![{name}](figures/{name})")
            else:
                L.append(f"Steady state, the normal displacements of the feed elements of each column against the "
                         f"sieve's normal displacement under them, and the feed's load on the sieve (as the paper's "
                         f"Figs. 6–15): ![{name}](figures/{name})")
            L.append("")
    # conclusions
    L.append("## The paper's conclusions")
    L.append("")
    for n in range(1, 8):
        verdict, text, checks = a["conclusions"][n]
        if text.strip(" .") == "":
            text = "This run has not the cases that decide it."
        L.append(f"{n}. **{CONCLUSION_TITLES[n]}** — reproduced: **{verdict}**. {text}")
        for name, ok in checks.items():
            if ok is not None:
                L.append(f"   - {name}: {'holds' if ok else 'does not hold'}")
        if n in DISAGREEMENT and verdict != "yes":
            L.append(f"   - Likely reason: {DISAGREEMENT[n]}")
    L.append("")
    # sensitivity
    if sens:
        L.append("## Sensitivity to the parameters the paper does not give")
        L.append("")
        base_head, rows = sens
        cols = list(base_head)
        L.append("Headline numbers (steady over 10–12 s; coasting time T as the mean over switch-off at "
                 f"{' and '.join(f'{t:g}' for t in SENS_T_OFFS)} s; M½ the half-turn moment without resistance), "
                 "model with the defaults, then the relative change for each parameter moved alone. "
                 "Tags are m_n/feed. The drive constants do not enter the half-turn (a constant moment).")
        L.append("")
        L.append("| parameter | " + " | ".join(cols) + " |")
        L.append("|---|" + "---|" * len(cols))
        ref = paper_headline()
        L.append("| paper | " + " | ".join(fmt(ref.get(k), 3) if k in ref else "–" for k in cols) + " |")
        L.append("| defaults | " + " | ".join(fmt(base_head[k], 4) for k in cols) + " |")
        for label, _, head in rows:
            L.append(f"| {label} | " + " | ".join(
                pct(rel(head[k], base_head[k]), 1) if head.get(k) is not None and base_head[k] else "–" for k in cols) + " |")
        L.append("")
    if calib:
        names, history, sigma_t, jac = calib
        L.append("## Least-squares calibration (defaults unchanged)")
        L.append("")
        L.append("Fitted: beta, c and psi; targets: the paper's steady A_x, A_y at " +
                 ", ".join(f"{m:.0f} kg/{f:g}" for m, f in HEAD_STEADY) + ", its velocities at feed 0.3 and its coasting "
                 "times at " + ", ".join(f"{m:.0f} kg/{100 * f:.0f} %" for m, f in HEAD_COAST) +
                 f". Residuals are relative, weighted by 1/sigma with sigma = {SIGMA['A']:g} (amplitudes: two digits), "
                 f"{SIGMA['v']:g} (velocities), and for the coasting times their ensemble scatter (std/mean/√"
                 f"{len(SENS_T_OFFS)}: " + ", ".join(f"{k} {v:.3f}" for k, v in sigma_t.items()) + "). Gauss–Newton "
                 "with the Jacobian from the sensitivity runs' central differences, steps held within "
                 f"±{TRUST[0]:g}° in beta, ±{TRUST[1]:g} in ln c, ±{TRUST[2]:g} in psi; a step that raises the cost "
                 "is halved. Each iterate is run in full; iterate 0 is the defaults. The coasting times' "
                 "differences in the Jacobian are of the same order as their chaotic scatter, so the fit can only "
                 "be as good as that.")
        L.append("")
        L.append("| iterate | beta [°] | c [N·m·s²] | psi | weighted cost | " + " | ".join(names) + " |")
        L.append("|---|---|---|---|---|" + "---|" * len(names))
        for i, (u, r, cost) in enumerate(history):
            L.append(f"| {i} | {u[0]:.2f} | {C0 * math.exp(u[1]):.3g} | {u[2]:.3f} | {cost:.1f} | " +
                     " | ".join(pct(x, 0) for x in r) + " |")
        best = min(range(len(history)), key=lambda i: history[i][2])
        u = history[best][0]
        L.append("")
        L.append(f"Best: iterate {best} (beta = {u[0]:.2f}°, c = {C0 * math.exp(u[1]):.3g} N·m·s², psi = {u[2]:.3f}), "
                 f"weighted cost {history[best][2]:.1f} against {history[0][2]:.1f} with the defaults. The defaults of "
                 "docs/model.md and the FMU are left as they are.")
        L.append("")
    return "\n".join(L) + "\n"


CONCLUSION_TITLES = {
    1: "Transient amplitudes are usually higher in coasting than in start-up, with feed too",
    2: "The feed lowers the y maxima of the transient resonance, up to 2× in coasting",
    3: "x and alpha maxima not explicitly influenced; the feed prolongs the coasting",
    4: "The feed does not visibly change the moment for the first half-turn",
    5: "Feed lowers the steady amplitudes, more at throw 3.2 (up to 9 %) than at 5.4 (up to 6 %)",
    6: "More feed makes the flights steadier: single-stroke below throw 3.3, double-stroke above",
    7: "Transport velocity: rises with the feed at throw 3.2; at 5.4 first rises, then halves",
}
DISAGREEMENT = {
    1: "the transient maxima depend on how fast the drive passes the rope resonances, i.e. on the drive "
       "constants and J_cn, which the paper does not give (see the sensitivity section).",
    2: "the y maxima of coasting are those of the slow passage through the suspension's resonances; the feed's damping "
       "there depends on the impact law's plastic contact and on psi, neither checked against the paper's numbers.",
    3: "the coasting time is set by the bearing constant c and the rotor inertia, both chosen (docs/model.md), and its last "
       "phase is chaotic (the ensemble scatter is given).",
    4: "—",
    5: "the paper's amplitudes have two significant digits: a 4 % difference between two of them is one unit in "
       "the last digit, so the ordering of small reductions is within its rounding.",
    6: "the verdict rests on the periodicity of the feed's load on the sieve, an indirect measure of the flights "
       "the paper judges from the feed elements' displacements (plotted in the column figures).",
    7: "the transport velocity depends on the sense of the body's orbit relative to the slope and on beta (neither given "
       "by the paper; see the sensitivity section), and the velocity of a light feed fluctuates from window to window.",
}


# --- main -----------------------------------------------------------------------------------


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--workers", type=int, default=2, help="local worker processes (default 2)")
    p.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler")
    p.add_argument("--no-cache", action="store_true", help="run every case afresh")
    p.add_argument("--cache", type=Path, default=ROOT / "out" / "reproduction-cache", help="cache folder")
    p.add_argument("--reduced", action="store_true", help="two steady cases, one transient, one half-turn (CI)")
    p.add_argument("--doc", type=Path, default=None, help="report path (default docs/paper-reproduction.md)")
    p.add_argument("--figures", type=Path, default=None, help="figure folder (default: figures/ beside the report)")
    p.add_argument("--fmu", type=Path, default=FMU, help="the SuspendedScreen FMU")
    p.add_argument("--motor-fmu", type=Path, default=MOTOR_FMU, help="the InductionMotor FMU (its Kloss drive)")
    return p.parse_args(argv)


def main(argv=None):
    args = parse(argv)
    clock = time.perf_counter()
    doc = args.doc or ROOT / "docs" / "paper-reproduction.md"
    fig_dir = args.figures or doc.parent / "figures"
    # private copies: the FMUs may be rebuilt while the cases run
    tmp = Path(tempfile.mkdtemp(prefix="reproduce-"))
    fmu_copies = (tmp / "SuspendedScreen.fmu", tmp / "InductionMotor.fmu")
    for source, copy in zip((args.fmu, args.motor_fmu), fmu_copies):
        shutil.copy(source, copy)
    fmu_sha = tuple(hashlib.sha256(f.read_bytes()).hexdigest() for f in fmu_copies)
    client, cluster, fmu_ref = make_client(args, fmu_copies)
    try:
        runner = Runner(client, fmu_ref, "".join(fmu_sha), args.cache, not args.no_cache)
        specs = main_specs(args.reduced)
        all_specs = specs["transient"] + specs["half_turn"] + specs["steady"]
        sens_mods = [] if args.reduced else [(label, mod) for _, label, mod in PERTURBATIONS]
        if not args.reduced:
            all_specs += headline_specs({})
            for _, mod in sens_mods:
                all_specs += headline_specs(mod)
        runner.run(all_specs, "cases")
        a = analyse(runner.results, args.reduced)
        if args.reduced:
            # conclusion 4 on the reduced set: the moment found at 40 % feed, tried at 0 % feed
            m_min = a["half_turn"][(11.0, 0.4, True)]
            trial = {"kind": "half_turn", "m_n": 11.0, "feed": 0.001, "params": {"M_r": rc.MR_INCREASED[11.0]}}
            lo = dict(trial, kind="half_turn_trial", moment=m_min - 0.05)
            hi = dict(trial, kind="half_turn_trial", moment=m_min + 0.05)
            runner.run([lo, hi], "half-turn at 0 % feed")
            ok = (not runner.results[key(lo)]) and runner.results[key(hi)]
            a["half_turn_pair"] = {"ok": bool(ok), "text": (
                f"11 kg, M_r = 0.2 N·m: the 40 % feed's minimal moment {m_min:.2f} N·m, tried at 0 % feed: "
                f"{m_min - 0.05:.2f} N·m {'fails' if not runner.results[key(lo)] else 'succeeds'}, "
                f"{m_min + 0.05:.2f} N·m {'succeeds' if runner.results[key(hi)] else 'fails'}")}
            a["conclusions"] = conclusions(a, runner.results)
        sens = calib = None
        if not args.reduced:
            base_head = headline(runner.results, {})
            rows = [(label, mod, headline(runner.results, mod)) for label, mod in sens_mods]
            sens = (base_head, rows)
            calib = calibrate(runner, base_head, rows, paper_headline(), coasting_sigma(a))
        made = figures(a, fig_dir)
        workers = f"scheduler {args.scheduler}" if args.scheduler else f"local cluster of {args.workers} worker processes"
        command = ".venv/bin/python scripts/reproduce.py" + (" --reduced" if args.reduced else "")
        meta = {"command": command, "wall": time.perf_counter() - clock, "ran": runner.ran, "cached": runner.cached,
                "workers": workers, "fmu_sha": fmu_sha}
        doc.parent.mkdir(parents=True, exist_ok=True)
        doc.write_text(report(a, sens, calib, made, meta))
        a["meta"] = meta
        print(f"wrote {doc} and {len(made)} figures in {fig_dir} in {meta['wall']:.0f} s", file=sys.stderr)
        return a
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
