"""The static torque-speed curves of the two drive models in one plot: the Kloss
characteristic of MODEL.md and the dq motor's equivalent circuit.

    python scripts/drive_curves.py      (writes docs/figures/drive-curves.png)
"""

import csv
import io
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def main():
    command = ["cargo", "run", "--release", "-q", "-p", "drives", "--example", "curves"]
    out = subprocess.run(command, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    speed = [-float(r["omega"]) for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(speed, [-float(r["M_kloss"]) for r in rows], label="Kloss (MODEL.md defaults)")
    ax.plot(speed, [-float(r["M_dq"]) for r in rows], label="dq motor, equivalent circuit")
    ax.set_xlabel("|omega| [rad/s]")
    ax.set_ylabel("|M| [N.m]")
    ax.set_title("Static curves of the drive models (negative drive sense shown as magnitudes)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    path = ROOT / "docs" / "figures" / "drive-curves.png"
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
