"""The feed profile against the paper's start-up table: alpha's start-up maximum (Tables 1–2, as
the reproduction reads it at the switch-off, the mean over its ensemble of perturbed starts,
`maxima_cases`) from 0 to 40 % feed at 11 and 20 kg on the 4 × 4 with the feed spread evenly,
thickest at the feed end (feed_share1..4 = 0.1/0.2/0.3/0.4: column 4 at the feed end), its
mirror, and evenly with the feed's centre moved as far towards the feed end (d0 = +0.3 m: the
same centre as the inlet-heavy profile), which separates the profile from the shift of the
feed's centre; and the growth of alpha_max from 0 to 30 % feed. The Kloss drive from rest,
supply off at 15 s, each run stopped there (`layout_convergence.at_switch_off`).

Writes OUT/feed_profile.csv (OUT: ./out unless --out names it; `--out data` in a checkout
replaces data/feed_profile.csv, which the reproduction's section "What sets the start-up
maxima" prints, `lines`) and prints the same table.

    screen-fmu feed-profile [--members 5] [--out DIR]
"""

import csv
from types import SimpleNamespace

from screen_fmu import paper
from screen_fmu.command_line import out_option, parser
from screen_fmu.paths import DATA, fmu_path
from screen_fmu.reproduction.maxima_cases import ENSEMBLE, spec, stats
from screen_fmu.reproduction.maxima_findings import FED, FEEDLESS, growth
from screen_fmu.reproduction.plan import key
from screen_fmu.studies.layout_convergence import at_switch_off

PROFILE_CSV = DATA / "feed_profile.csv"
INLET_HEAVY = (0.1, 0.2, 0.3, 0.4)
PROFILES = [
    ("even", {}),
    ("inlet-heavy 0.1/0.2/0.3/0.4", {"params": {f"feed_share{j}": s for j, s in enumerate(INLET_HEAVY, 1)}}),
    ("outlet-heavy 0.4/0.3/0.2/0.1", {"params": {f"feed_share{j}": s for j, s in enumerate(INLET_HEAVY[::-1], 1)}}),
    ("even, d0 = +0.3 m", {"params": {"d0": 0.3}}),
]
FIELDS = ["profile", "m_n", "feed", "alpha_start", "alpha_start_sd", "members"]


def measure(members):
    """The rows of data/feed_profile.csv: each profile, unbalance and feed with alpha's start-up
    maximum (rad), its standard deviation over the members and their number."""
    rows, screen_fmu = [], fmu_path()
    for label, move in PROFILES:
        for m_n in paper.UNBALANCES:
            for feed in paper.FEEDS:
                specs = [spec(m_n, feed, i, move) for i in members]
                results = {key(s): SimpleNamespace(**at_switch_off(screen_fmu, s)) for s in specs}
                mean, sd = stats(results, m_n, feed, members, move, quantities=("alpha_start",))["alpha_start"]
                rows.append([label, m_n, feed, mean, sd, len(members)])
    return rows


def read(path=PROFILE_CSV):
    """The file's rows by (profile, m_n, feed): alpha's start-up maximum and its spread; {} without it."""
    if not path.exists():
        return {}
    with open(path, newline="") as f:
        return {
            (r["profile"], float(r["m_n"]), float(r["feed"])): (float(r["alpha_start"]), float(r["alpha_start_sd"]))
            for r in csv.DictReader(f)
        }


def lines(path=PROFILE_CSV):
    """The table of the reproduction's section "What sets the start-up maxima" (none without the file)."""
    found = read(path)
    if not found:
        return []
    profiles = list(dict.fromkeys(p for p, _, _ in found))
    feeds = sorted({f for _, _, f in found})
    ms = sorted({m for _, m, _ in found})
    ref = {m: paper.value(m, FED, "alpha_start") / paper.value(m, FEEDLESS, "alpha_start") for m in ms}
    out = [
        "",
        "The feed profile along the riddle (`feed_share1..4`, column 4 at the feed end), alpha's start-up maximum "
        "in mrad (the ensemble's mean) from 0 to 40 % feed and its growth from 0 to 30 % (the paper: "
        + ", ".join(f"{ref[m]:.2f} at {m:.0f} kg" for m in ms)
        + "); the even profile at d0 = +0.3 m has the inlet-heavy profile's centre of the feed. From "
        "data/feed_profile.csv, written by `screen-fmu feed-profile --out data`:",
        "",
        "| profile | m_n | " + " | ".join(f"{100 * f:.0f} %" for f in feeds) + " | 30 % / 0 % |",
        "|---|---|" + "---|" * len(feeds) + "---|",
    ]
    grown = {}
    for p in profiles:
        for m in ms:
            grown[(p, m)] = growth({(m, f): {"alpha_start": found[(p, m, f)][0]} for f in feeds}, m)
            cells = [f"{1e3 * found[(p, m, f)][0]:.3f}" for f in feeds]
            out.append(f"| {p} | {m:.0f} kg | " + " | ".join(cells) + f" | {grown[(p, m)]:.2f} |")
    nearest = {m: min(profiles, key=lambda p, m=m: abs(grown[(p, m)] - ref[m])) for m in ms}
    out += [
        "",
        "Nearest the paper's growth: "
        + "; ".join(f"at {m:.0f} kg {nearest[m]} ({grown[(nearest[m], m)]:.2f} against {ref[m]:.2f})" for m in ms)
        + ".",
    ]
    return out


def main(argv=None, prog=None):
    p = parser(prog, __doc__)
    p.add_argument("--members", type=int, default=len(ENSEMBLE), help="ensemble members per case (0, 1, …)")
    out_option(p, PROFILE_CSV.name)
    args = p.parse_args(argv)
    rows = measure(list(range(args.members)))
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / PROFILE_CSV.name
    with open(path, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(FIELDS)
        writer.writerows([r[:3] + [f"{r[3]:.9g}", f"{r[4]:.3g}", r[5]] for r in rows])
    print("\n".join(lines(path)))
    print(f"wrote {path}")
