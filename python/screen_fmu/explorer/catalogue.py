"""The FMUs the explorer offers, found once when it starts: the SuspendedScreen FMUs (the
package's, beside `paths.SCREEN_FMU`, and those under a `--fmu-dir`) by name, the motor FMU, and
what their modelDescriptions say of each parameter the page sets (unit, bounds, start value,
description) and of the feed's layout (columns, layers, `feed_share<j>`). A page names an FMU;
only a name found here is ever opened."""

import re
from dataclasses import dataclass
from pathlib import Path

from fmpy import read_model_description

from screen_fmu.errors import ScreenFmuError
from screen_fmu.paths import MOTOR_FMU, SCREEN_FMU


@dataclass(frozen=True)
class Variable:
    """A parameter as its modelDescription declares it (bounds None where it declares none)."""

    name: str
    unit: str
    start: float | None
    low: float | None
    high: float | None
    description: str


@dataclass(frozen=True)
class Model:
    """One FMU's parameters by name and the feed's layout of a screen: columns (`y_sieve<j>`)
    and layers (`x_layer<i>`), 0 for a motor."""

    path: Path
    variables: dict
    columns: int
    layers: int

    @classmethod
    def read(cls, path):
        """The modelDescription of the FMU (or of the XML file) at `path`."""
        md = read_model_description(str(path))
        variables = {
            v.name: Variable(
                v.name, v.unit or "", _number(v.start), _number(v.min), _number(v.max), v.description or ""
            )
            for v in md.modelVariables
        }
        names = list(variables)
        return cls(Path(path), variables, _count(names, "y_sieve"), _count(names, "x_layer"))

    def feed_shares(self):
        """The names of the feed profile's shares that the FMU has (`feed_share<j>`, one a column)."""
        return [f"feed_share{j}" for j in range(1, self.columns + 1) if f"feed_share{j}" in self.variables]

    def element(self, i, j):
        """The normal displacement of the feed element of layer i (from the sieve up), column j."""
        return f"y_{i}{j}" if self.columns <= 9 and self.layers <= 9 else f"y_{i}_{j}"

    def column_outputs(self):
        """What the columns' figure samples: each element's and the sieve's normal displacement
        under each column, and the feed's load on the sieve (those the FMU has)."""
        names = [self.element(i, j) for j in range(1, self.columns + 1) for i in range(1, self.layers + 1)]
        names += [f"y_sieve{j}" for j in range(1, self.columns + 1)] + ["F_sieve"]
        return [n for n in names if n in self.variables]


@dataclass(frozen=True)
class Catalogue:
    """The screen FMUs by name (in the order found) and the motor FMU."""

    screens: dict
    motor: Model

    @classmethod
    def find(cls, fmu_dirs=(), package_dir=SCREEN_FMU.parent, motor=MOTOR_FMU):
        """The package's screen FMUs (SuspendedScreen*.fmu beside SCREEN_FMU) and those under
        each of `fmu_dirs`; the motor is the package's, or else the first InductionMotor.fmu
        of `fmu_dirs`. A name found twice is kept with its folder's name."""
        screens = {}
        for folder in (package_dir, *map(Path, fmu_dirs)):
            if folder != package_dir and not folder.is_dir():
                raise ScreenFmuError(f"--fmu-dir {folder}: not a folder")
            for path in sorted(folder.glob("SuspendedScreen*.fmu")):
                name = path.stem if path.stem not in screens else f"{path.stem} ({folder.name})"
                screens.setdefault(name, Model.read(path))
        motors = [Path(motor)] + [Path(d) / "InductionMotor.fmu" for d in fmu_dirs]
        found = next((m for m in motors if m.is_file()), None)
        if not screens or found is None:
            raise ScreenFmuError(
                f"no SuspendedScreen*.fmu and InductionMotor.fmu under {package_dir} or a --fmu-dir: "
                "build them with scripts/build-fmus"
            )
        return cls(screens, Model.read(found))

    def screen(self, name):
        """The screen FMU of that name; ScreenFmuError for any other."""
        if name not in self.screens:
            raise ScreenFmuError(f"no screen FMU named {name!r}: one of {', '.join(self.screens)}")
        return self.screens[name]


def _number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def _count(names, prefix):
    """How many of prefix1, prefix2, … are among `names` without a gap."""
    found = {int(m.group(1)) for n in names if (m := re.fullmatch(re.escape(prefix) + r"([0-9]+)", n))}
    n = 0
    while n + 1 in found:
        n += 1
    return n
