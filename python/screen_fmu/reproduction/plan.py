"""The cases of the reproduction as the report names them (`Spec`: what `cases.task_of` makes a
`case.Case` of), their keys in the results, and the context the report's sections share."""

import json
from dataclasses import asdict, dataclass, field, replace

from screen_fmu import paper

T_OFF = 15.0  # the switch-off of the paper's transients (and of the motor FMU's default)
T_OFFS = [T_OFF + 0.25 * k for k in range(-3, 4)]  # the ensemble of switch-off times around it
SENS_T_OFFS = [14.75, 15.25]  # the (smaller) ensemble of the sensitivity runs
SPEED_FEEDS = (0.001, 0.4)  # vibrator speed figures: 0 % and 40 % feed
COLUMN_FEEDS = (0.1, 0.4)  # steady column figures: a light and a heavy feed
STEADY_STOP = 20.0  # steady runs go on past 12 s for the window-to-window scatter


@dataclass
class Findings:
    """What the sections found, each under its own name, for the sections after it."""

    steady: dict = field(default_factory=dict)  # (m_n, feed): the steady case's result
    transient: dict = field(default_factory=dict)  # (m_n, feed): the ensemble (`transient.ensemble`)
    half_turn: dict = field(default_factory=dict)  # (m_n, feed, resistance): the minimal moment, N·m
    half_turn_pair: dict | None = None  # the reduced set's trial of one moment at another feed
    figures: list = field(default_factory=list)  # the figures' file names
    conclusions: dict = field(default_factory=dict)  # number: its `transient_verdicts.Verdict`
    sensitivity: tuple | None = None  # (headline with the defaults, [(label, mod, headline)])
    maxima: dict | None = None  # `maxima.analyse`
    preset: dict | None = None  # label: (maxima within 25 %, of how many)
    rejudged: dict | None = None  # the conclusions with the preset
    meta: dict | None = None  # how the run was made (`command.main`)


@dataclass
class Context:
    """What the sections share: the runner (results by key, and more cases run on demand), the
    run's options, the FMUs' start values, and what each section found (`found`) for the
    sections after it."""

    runner: object
    reduced: bool
    fig_dir: object
    screen: dict  # the screen FMU's start values by name
    motor: dict  # the motor FMU's start values by name
    found: Findings = field(default_factory=Findings)

    @property
    def results(self):
        return self.runner.results


# The parts of a modification: screen start values, factors on the screen's start values, motor
# start values, factors on the motor's start values.
PARTS = ("params", "scale", "drive", "drive_scale")


@dataclass(frozen=True)
class Spec:
    """A case of the report by what sets it apart: its kind (steady, transient, half_turn,
    half_turn_trial), the paper's case (m_n, feed), the steady run's stop or the transient's
    switch-off, a modification (`PARTS`, each as sorted (name, value) pairs; `part` reads one
    as a dict), whether the figures' traces are kept, a half-turn trial's moment. Hashable: the
    key of its result; `cases.task_of` makes it the `case.Case` a worker runs."""

    kind: str
    m_n: float
    feed: float
    stop: float | None = None
    t_off: float | None = None
    params: tuple = ()
    scale: tuple = ()
    drive: tuple = ()
    drive_scale: tuple = ()
    trace: bool = False
    moment: float | None = None

    @classmethod
    def of(cls, kind, m_n, feed, mod=None, **fields):
        """The spec with the modification `mod` ({part: {name: value}})."""
        parts = {part: tuple(sorted(values.items())) for part, values in (mod or {}).items() if values}
        return cls(kind, m_n, feed, **parts, **fields)

    def part(self, name):
        return dict(getattr(self, name))

    def mod(self):
        return {part: self.part(part) for part in PARTS if getattr(self, part)}

    def merged(self, mod):
        """The spec with each part of `mod` merged into its own (the spec's own values kept, as
        a half-turn's M_r)."""
        return replace(self, **{p: tuple(sorted(merged({p: self.part(p)}, mod)[p].items())) for p in mod if mod[p]})

    def text(self):
        """The spec as canonical JSON (the cache's key)."""
        given = {k: v for k, v in asdict(self).items() if v is not None and v is not False and v != ()}
        return json.dumps(given, sort_keys=True)


def key(spec):
    """The key of a spec's result in the runner's results."""
    return spec


def merged(mod, more):
    """The modification `mod` with each part of `more` merged into its own (`mod`'s own values
    kept)."""
    out = dict(mod)
    for part, values in more.items():
        if values:
            out[part] = {**values, **mod.get(part, {})}
    return out


def steady_spec(m_n, feed, stop=STEADY_STOP, mod=None, trace=False):
    return Spec.of("steady", m_n, feed, mod, stop=stop, trace=trace)


def transient_spec(m_n, feed, t_off, mod=None, trace=False):
    return Spec.of("transient", m_n, feed, mod, t_off=t_off, trace=trace)


def half_turn_spec(m_n, feed, resistance, mod=None):
    mod = dict(mod or {})
    if resistance:
        mod["params"] = {**mod.get("params", {}), "M_r": paper.M_R_INCREASED[m_n]}
    return Spec.of("half_turn", m_n, feed, mod)
