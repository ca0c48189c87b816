"""The verdicts on the paper's conclusions 5–7, from the steady cases."""

import numpy as np

from screen_fmu import paper
from screen_fmu.reproduction.steady import stroke_kind
from screen_fmu.reproduction.transient_verdicts import Verdict, graded


def verdicts(found):
    """Conclusions 5–7 by number: a `Verdict` as `transient_verdicts.verdicts`."""
    return {
        5: feed_lowers_amplitudes(found.steady),
        6: feed_steadies_flights(found.steady),
        7: transport_velocity(found.steady),
    }


def feed_lowers_amplitudes(st):
    """Conclusion 5: steady amplitudes reduced by the feed, more at throw 3.2 (up to 9 %) than at
    5.4 (6 %)."""
    red = {}
    parts = []
    for m in paper.UNBALANCES:
        if (m, 0.001) in st and (m, 0.4) in st:
            rx = 1 - st[(m, 0.4)].A_x / st[(m, 0.001)].A_x
            ry = 1 - st[(m, 0.4)].A_y / st[(m, 0.001)].A_y
            red[m] = max(rx, ry)
            px = 1 - paper.value(m, 0.4, "A_x") / paper.value(m, 0.001, "A_x")
            py = 1 - paper.value(m, 0.4, "A_y") / paper.value(m, 0.001, "A_y")
            parts.append(
                f"throw {paper.THROW[m]} ({m:.0f} kg): 40 % feed lowers A_x by {100 * rx:.1f} %, "
                f"A_y by {100 * ry:.1f} % "
                f"(paper's table: {100 * px:.1f} %, {100 * py:.1f} %)"
            )
    checks5 = {
        "feed lowers the steady amplitudes": all(v > 0 for v in red.values()) if red else None,
        "lowered more at throw 3.2 than at 5.4": (red[11.0] > red[20.0]) if len(red) == 2 else None,
    }
    decided = [v for v in checks5.values() if v is not None]
    return Verdict(graded(decided), "; ".join(parts) + ".", checks5)


def feed_steadies_flights(st):
    """Conclusion 6: more feed, steadier flights; single-stroke below throw 3.3, double-stroke
    above."""
    parts, trend = [], []
    for m in paper.UNBALANCES:
        ds = [(f, st[(m, f)]) for f in paper.FEEDS[1:] if (m, f) in st]
        if len(ds) >= 2:
            d1s = ", ".join(f"{s.d1:.2f}" for _, s in ds)
            d2s = ", ".join(f"{s.d2:.2f}" for _, s in ds)
            kp = ", ".join(f"{s.k_p:.2f}" for _, s in ds)
            kinds = [stroke_kind(s) for _, s in ds]
            heavy = kinds[-1]
            want = "single-stroke" if m < 15 else "double-stroke"
            regular = min(ds[-1][1].d1, ds[-1][1].d2) < min(ds[0][1].d1, ds[0][1].d2)
            trend.append((m, regular, heavy == want))
            parts.append(
                f"{m:.0f} kg (k_p {kp} for feed 10–40 %): revolution-to-revolution difference of the sieve "
                f"load d1 = {d1s}, over two revolutions d2 = {d2s}, i.e. "
                + ", ".join(f"{100 * f:.0f} % {k}" for (f, _), k in zip(ds, kinds))
                + f"; more regular at 40 % than at 10 %: {'yes' if regular else 'no'}"
            )
    if trend:
        ok6 = all(r and k for _, r, k in trend)
        v6 = "yes" if ok6 else ("partly" if any(r or k for _, r, k in trend) else "no")
    else:
        v6 = "not run"
    return Verdict(v6, "; ".join(parts) + ".", {})


def transport_velocity(st):
    """Conclusion 7: transport velocity: at 3.2 rises above 0.1 of feed; at 5.4 first rises, then
    halves."""
    parts, checks7 = [], {}
    for m in paper.UNBALANCES:
        vs = {f: st[(m, f)].v_transport for f in paper.FEEDS[1:] if (m, f) in st}
        if len(vs) == 4:
            sc = {f: np.ptp([w.v_transport for w in st[(m, f)].windows]) for f in vs}
            parts.append(
                f"{m:.0f} kg: v = "
                + ", ".join(f"{vs[f]:.3f}" for f in vs)
                + " m/s for feed 10–40 % (paper "
                + ", ".join(f"{paper.value(m, f, 'v'):.3f}" for f in vs)
                + "); window-to-window range "
                + ", ".join(f"{sc[f]:.3f}" for f in vs)
            )
            ratios = [vs[f] / paper.value(m, f, "v") for f in vs]
            parts[-1] += f"; model/paper {min(ratios):.2f}–{max(ratios):.2f}"
            if m < 15:
                checks7["3.2: v rises with the feed above 0.1"] = vs[0.4] > vs[0.1] and vs[0.3] > vs[0.1]
            else:
                vmax = max(vs.values())
                checks7["5.4: v first rises (0.1 to 0.2)"] = vs[0.2] > vs[0.1]
                checks7["5.4: v at 40 % falls to about half the maximum (< 0.7 of it)"] = vs[0.4] < 0.7 * vmax
    decided = list(checks7.values())
    return Verdict(graded(decided), "; ".join(parts) + ".", checks7)
