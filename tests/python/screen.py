"""The Kloss drive of docs/model.md and the core's steady state, for the co-simulation tests; the
amplitude measurement is the one of scripts/measure.py."""

import sys

from conftest import DATA, ROOT

sys.path.insert(0, str(ROOT / "scripts"))
from measure import amplitude_per_revolution  # noqa: E402

# Kloss characteristic, default (negative) drive sense: synchronous speed, breakdown moment, slip.
OMEGA_S, M_K, S_K = -104.72, -60.0, 0.25


def kloss(omega):
    """M = 2·M_k·s·s_k / (s² + s_k²), s = (omega_s − omega)/omega_s."""
    s = (OMEGA_S - omega) / OMEGA_S
    return 2.0 * M_K * s * S_K / (s * s + S_K * S_K)


def reference():
    """The model core's steady state (kept equal to the core by tests/steady_reference.rs)."""
    rows = (DATA / "steady_core.csv").read_text().splitlines()[1:]
    return {q: float(v) for q, v in (row.split(",") for row in rows)}


__all__ = ["amplitude_per_revolution", "kloss", "reference"]
