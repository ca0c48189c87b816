"""Where the package finds the FMUs, the SSP of the pair and the data files it reads.

    from screen_fmu.paths import fmu_path, ssp_path

    fmu_path()                    # SuspendedScreen.fmu
    fmu_path("InductionMotor")    # InductionMotor.fmu
    ssp_path()                    # ScreenDrive.ssp, the pair

The FMUs are looked for in the folder named by the environment variable SCREEN_FMU_DIR if it is
set; else, in a checkout (an editable install), in its `target/fmu/` (scripts/build-fmus makes
them there); else among the files the wheel carries (`carried/` inside the installed package).
`fmu_path(model, folder)` takes any other folder, e.g. one holding a layout's
`SuspendedScreen_8x4.fmu`. What is not found raises `ScreenFmuError` naming the folders looked in
and the two ways to get the FMUs.

`SCREEN_FMU`, `MOTOR_FMU` and `FMU_DIR` are where the FMUs are, or where the first folder
looked in would hold them; `DATA` is the folder of paper.csv and presets.csv (the wheel's
copies, or the checkout's data/); `ROOT` the checkout the package runs from, or None.
"""

import os
from pathlib import Path

from screen_fmu.errors import ScreenFmuError

PACKAGE = Path(__file__).resolve().parent
# The files a wheel carries: both FMUs, the SSP, data/paper.csv, data/presets.csv and the
# libcosim system structure (scripts/build-wheel puts them here; a checkout has no such folder).
CARRIED = PACKAGE / "carried"
ENVIRONMENT = "SCREEN_FMU_DIR"
MODELS = ("SuspendedScreen", "InductionMotor")
SSP = "ScreenDrive.ssp"


def _checkout():
    """The checkout holding the package's sources (python/screen_fmu beside Cargo.toml), or None."""
    root = PACKAGE.parents[1]
    return root if PACKAGE.parent.name == "python" and (root / "Cargo.toml").is_file() else None


ROOT = _checkout()


def folders():
    """The folders looked in for the FMUs, in order."""
    if os.environ.get(ENVIRONMENT):
        return [Path(os.environ[ENVIRONMENT])]
    return [ROOT / "target" / "fmu"] if ROOT else [CARRIED]


def _find(name, folder):
    candidates = [Path(folder)] if folder is not None else folders()
    for candidate in candidates:
        if (candidate / name).is_file():
            return candidate / name
    looked = ", ".join(str(c) for c in candidates)
    raise ScreenFmuError(
        f"{name} not found (looked in {looked}): build it in a checkout with scripts/build-fmus, "
        f"or pip install the wheel of screen-fmu that carries it (scripts/build-wheel writes it), "
        f"or name its folder in {ENVIRONMENT}"
    )


def fmu_path(model="SuspendedScreen", folder=None):
    """The path of the FMU `model` (its file name without .fmu) in `folder`, or in the first of
    `folders()` that has it; raises ScreenFmuError saying where it looked."""
    return _find(f"{model}.fmu", folder)


def ssp_path(folder=None):
    """The path of ScreenDrive.ssp, the pair as an SSP, found as `fmu_path` finds an FMU."""
    return _find(SSP, folder)


def _located(name):
    """Where `name` is, or else where the first folder looked in would hold it (never raises)."""
    try:
        return _find(name, None)
    except ScreenFmuError:
        return folders()[0] / name


SCREEN_FMU = _located("SuspendedScreen.fmu")
MOTOR_FMU = _located("InductionMotor.fmu")
FMU_DIR = SCREEN_FMU.parent
DATA = CARRIED if (CARRIED / "paper.csv").is_file() else (ROOT or PACKAGE) / "data"
# The libcosim system structure of the pair (its sources are set to the FMUs found).
OSP_STRUCTURE = ROOT / "scripts" / "osp" / "OspSystemStructure.xml" if ROOT else CARRIED / "OspSystemStructure.xml"
