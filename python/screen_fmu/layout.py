"""The feed's layout of a SuspendedScreen FMU, C columns × L layers, read from the names of its
variables (the 4 × 4 of the default FMU is one layout): `y_<i><j>` is the normal displacement
of the feed element of layer i (from the sieve up) in column j (from the discharge end) while
C ≤ 9 and L ≤ 9, `y_<i>_<j>` otherwise; `y_sieve<j>` the sieve's under column j, `x_layer<i>`
layer i's position along the riddle and `feed_share<j>` the share of the feed column j carries.
"""

import re
from dataclasses import dataclass

from screen_fmu.errors import ScreenFmuError


@dataclass(frozen=True)
class Layout:
    columns: int
    layers: int

    @classmethod
    def of(cls, names):
        """The layout of an FMU (or a record, or a trace) from its variable names: as many
        columns as `y_sieve<j>` and as many layers as `x_layer<i>` (or, without those, as feed
        elements in column 1); a master's record has the layers' positions only (0 columns)."""
        names = list(names)
        columns, layers = (_count(names, prefix) for prefix in ("y_sieve", "x_layer"))
        if columns and not layers:
            layers = max(_count(names, "y_", "1"), _count(names, "y_", "_1"))
        if not columns and not layers:
            raise ScreenFmuError(
                f"no feed layout among the variables ({columns} y_sieve<j>, {layers} x_layer<i>): "
                "not a SuspendedScreen FMU or its record"
            )
        return cls(columns, layers)

    def element(self, i, j):
        """The name of the normal displacement of the feed element of layer i, column j."""
        return f"y_{i}{j}" if self.columns <= 9 and self.layers <= 9 else f"y_{i}_{j}"

    def elements(self):
        """Every feed element's displacement, layer by layer from the sieve up."""
        return [self.element(i, j) for i in range(1, self.layers + 1) for j in range(1, self.columns + 1)]

    def sieve(self):
        return [f"y_sieve{j}" for j in range(1, self.columns + 1)]

    def layer_positions(self):
        return [f"x_layer{i}" for i in range(1, self.layers + 1)]

    def feed_shares(self):
        return [f"feed_share{j}" for j in range(1, self.columns + 1)]


def _count(names, prefix, suffix=""):
    """How many of 1, 2, … stand between `prefix` and `suffix` among `names` without a gap."""
    pattern = re.escape(prefix) + r"([0-9]+)" + re.escape(suffix)
    found = {int(m.group(1)) for n in names if (m := re.fullmatch(pattern, n))}
    n = 0
    while n + 1 in found:
        n += 1
    return n
