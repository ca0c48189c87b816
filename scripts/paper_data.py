"""The numbers the paper reports (its steady table and Tables 1–3), by case, as data/paper.csv
holds them (SI units; an empty field where the paper gives none)."""

import csv
from pathlib import Path

PAPER_CSV = Path(__file__).resolve().parent.parent / "data" / "paper.csv"
THROW = {11.0: 3.2, 20.0: 5.4}  # the paper's throw numbers of its two unbalances m_n, kg


def _number(field):
    return float(field) if field else None


with open(PAPER_CSV, newline="") as _file:
    ROWS = [{k: _number(v) for k, v in row.items()} for row in csv.DictReader(_file)]

UNBALANCES = sorted({r["m_n"] for r in ROWS})  # m_n, kg
FEEDS = sorted({r["feed"] for r in ROWS})  # feed mass / m_o; 0.001 stands for "no feed" (0 %)
# steady state: (A_x, A_y, v_transport); None where the paper gives no velocity
STEADY = {(r["m_n"], r["feed"]): (r["A_x"], r["A_y"], r["v"]) for r in ROWS}
# Tables 1 (11 kg) and 2 (20 kg): start-up (x, y, alpha) maxima; coasting (x, y, alpha) maxima
# and coasting time
TRANSIENT = {
    m_n: {
        r["feed"]: (
            (r["x_start"], r["y_start"], r["alpha_start"]),
            (r["x_coast"], r["y_coast"], r["alpha_coast"], r["t_coast"]),
        )
        for r in ROWS
        if r["m_n"] == m_n
    }
    for m_n in UNBALANCES
}
# Table 3: minimal moment of the first half-turn at the increased resistance, N·m
HALF_TURN = {m_n: {r["feed"]: r["M_half_turn"] for r in ROWS if r["m_n"] == m_n} for m_n in UNBALANCES}
