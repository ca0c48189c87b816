"""The seven conclusions of the paper judged with the preset paper_fit (data/presets.csv) beside
the defaults: the cases of the steady, transient and half-turn sections run with the preset,
analysed by those sections and judged by the same verdicts (`conclusions.judged`); the defaults'
verdicts are those of the section "The paper's conclusions"."""

from screen_fmu.reproduction import conclusions, half_turn, preset, steady, transient
from screen_fmu.reproduction.plan import Context, key

SECTIONS = (steady, transient, half_turn)


class Results:
    """The results of the specs with a modification merged in, looked up by the plain spec's key."""

    def __init__(self, runner, mod):
        self.runner, self.mod = runner, mod

    def key(self, k):
        return key(k.merged(self.mod))

    def __getitem__(self, k):
        return self.runner.results[self.key(k)]

    def __contains__(self, k):
        return self.key(k) in self.runner.results

    def get(self, k, default=None):
        return self[k] if k in self else default


class Modified:
    """A runner that runs every spec with a modification merged in."""

    def __init__(self, runner, mod):
        self.runner, self.mod = runner, mod
        self.results = Results(runner, mod)

    def run(self, specs, desc):
        return self.runner.run([s.merged(self.mod) for s in specs], desc)


def modified(ctx):
    """The context of the preset's runs (what its sections find in its own `a`)."""
    return Context(Modified(ctx.runner, preset.mod_of()), ctx.reduced, ctx.fig_dir, ctx.screen, ctx.motor)


def plan(ctx):
    sub = modified(ctx)
    return [s.merged(sub.runner.mod) for module in SECTIONS for s in module.plan(sub)]


def section(ctx):
    """Each conclusion's verdict with the defaults and the preset, and the preset's evidence."""
    sub = modified(ctx)
    for module in SECTIONS:
        module.section(sub)  # the analysis in sub.found; its Markdown is the defaults' sections' twin
    by_label = {"defaults": ctx.found.conclusions, preset.PRESET: conclusions.judged(sub.found)}
    ctx.found.rejudged = by_label[preset.PRESET]
    L = ["## The conclusions with the preset", ""]
    L.append(
        'The verdicts of "The paper\'s conclusions" above, with the defaults and with `paper_fit`: the steady, '
        "transient and half-turn cases run again with the preset (timed in the header)."
    )
    L += ["", "| conclusion | " + " | ".join(by_label) + " |", "|---" * (1 + len(by_label)) + "|"]
    for n in sorted(by_label["defaults"]):
        L.append(f"| {n} | " + " | ".join(v[n].verdict for v in by_label.values()) + " |")
    for label, verdicts in by_label.items():
        L += ["", f"{label}:", ""]
        L += [f"{n}. {v.verdict}: {v.text}" for n, v in sorted(verdicts.items())]
    return L + [""]
