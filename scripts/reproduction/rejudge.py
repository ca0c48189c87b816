"""The seven conclusions of the paper judged with a preset (data/presets.csv) as well as with the
defaults: the reproduction's cases run once per parameter set and judged by
scripts/reproduce.py's `conclusions`.

    .venv/bin/python -m scripts.reproduction.rejudge [--preset paper_fit] [--workers 2]
"""

import argparse
import hashlib
import sys
import time
from pathlib import Path

from scripts.reproduction import fit, maxima

sys.path.insert(0, str(maxima.SCRIPTS))
import reproduce  # noqa: E402

# the motor FMU's parameter -> the key of a spec's "drive" (scripts/repro_cases.py)
DRIVE_KEYS = {fmu: key for key, fmu in maxima.rc.DRIVE_PARAMETERS.items()}


def mod_of(preset):
    """A spec modification that applies preset `preset`: screen parameters and drive constants."""
    where = {r["parameter"]: r["fmu"] for r in fit.read_presets() if r["preset"] == preset}
    values = fit.preset_values(preset)
    return {"params": {n: v for n, v in values.items() if where[n] == "screen"},
            "drive": {DRIVE_KEYS[n]: v for n, v in values.items() if where[n] == "motor"}}


def modified(spec, mod):
    """`spec` with `mod` merged in (its own parameters, as the half-turn's M_r, kept)."""
    out = dict(spec)
    for part, values in mod.items():
        if values:
            out[part] = {**values, **spec.get(part, {})}
    return out


def judged(runner, mod, reduced=False):
    """The reproduction's analysis and conclusions under `mod` ({}: the defaults)."""
    specs = reproduce.main_specs(reduced)
    plain = specs["transient"] + specs["half_turn"] + specs["steady"]
    runner.run([modified(s, mod) for s in plain], "cases")
    res = {reproduce.key(s): runner.results[reproduce.key(modified(s, mod))] for s in plain}
    a = reproduce.analyse(res, reduced)
    return a, reproduce.conclusions(a, res)


def section(by_label):
    """Markdown: each conclusion's verdict and evidence under each parameter set."""
    labels = list(by_label)
    out = ["## The conclusions with the preset", "", "| conclusion | " + " | ".join(labels) + " |",
           "|---" * (1 + len(labels)) + "|"]
    for n in sorted(next(iter(by_label.values()))):
        out.append(f"| {n} | " + " | ".join(by_label[label][n][0] for label in labels) + " |")
    for label in labels:
        out += ["", f"{label}:", ""]
        out += [f"{n}. {verdict}: {text}" for n, (verdict, text, _) in sorted(by_label[label].items())]
    return "\n".join(out) + "\n"


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--preset", default=fit.PRESET, help="the preset of data/presets.csv")
    p.add_argument("--workers", type=int, default=2, help="local worker processes (default 2)")
    p.add_argument("--reduced", action="store_true", help="the reproduction's reduced case set")
    p.add_argument("--cache", type=Path, default=reproduce.ROOT / "out" / "reproduction-cache", help="cache folder")
    p.add_argument("--markdown", type=Path, default=maxima.ROOT / "out" / "rejudge.md", help="the section")
    return p.parse_args(argv)


def main(argv=None):
    args = parse(argv)
    clock = time.perf_counter()
    args.scheduler = None
    with maxima.private_fmus() as fmus:
        client, cluster, fmu_ref = reproduce.make_client(args, fmus)
        try:
            sha = "".join(hashlib.sha256(f.read_bytes()).hexdigest() for f in fmus)
            runner = reproduce.Runner(client, fmu_ref, sha, args.cache, True)
            by_label = {label: judged(runner, mod, args.reduced)[1]
                        for label, mod in (("defaults", {}), (args.preset, mod_of(args.preset)))}
        finally:
            client.close()
            cluster.close()
    args.markdown.write_text(section(by_label))
    print(f"wrote {args.markdown} in {time.perf_counter() - clock:.0f} s ({runner.ran} cases run)", file=sys.stderr)


if __name__ == "__main__":
    main()
