"""Fits the preset paper_fit (`screen_fmu.reproduction.fit`): Levenberg–Marquardt over d0,
J_rotor, c, psi and M_k, its transients on Dask as the reproduction's (`screen-fmu reproduce`),
cached per case under OUT/reproduction-cache. Takes (iterations × (fitted parameters + 1) + 2)
× 10 transients, minutes on two workers. Writes the presets with the fitted paper_fit to
OUT/presets.csv and the fit's history to OUT/fit.json (OUT: ./out unless --out names it);
`--presets data/presets.csv` in a checkout rewrites the presets the FMU is built with (then
scripts/build-fmus, and the report, `screen-fmu reproduce`, runs the preset's cases).

    screen-fmu fit-preset [--iterations 4] [--workers 2] [--out DIR] [--presets PATH]
"""

import json
import shutil
import sys
from pathlib import Path

from screen_fmu.command_line import out_option, parser
from screen_fmu.paths import fmu_path
from screen_fmu.reproduction import cache, fit


def parse(argv, prog=None):
    p = parser(prog, __doc__)
    p.add_argument("--workers", type=int, default=2, help="local worker processes (default 2)")
    p.add_argument("--iterations", type=int, default=4, help="Levenberg–Marquardt iterations")
    out_option(p, "presets.csv, fit.json and the cache")
    p.add_argument("--cache", type=Path, default=None, help="cache folder (default: OUT/reproduction-cache)")
    p.add_argument("--presets", type=Path, default=None, help="the presets file to write (default: OUT/presets.csv)")
    return p.parse_args(argv)


def main(argv=None, prog=None):
    args = parse(argv, prog)
    presets = args.presets or args.out / "presets.csv"
    tmp, copies, fmu_sha = cache.private_copies(fmu_path("SuspendedScreen"), fmu_path("InductionMotor"))
    client, cluster, fmu_ref = cache.make_client(None, args.workers, copies)
    try:
        cache_dir = args.cache or args.out / "reproduction-cache"
        runner = cache.Runner(client, fmu_ref, "".join(fmu_sha), cache_dir, True)
        best, history = fit.fit(runner, args.iterations, log=lambda s: print(s, file=sys.stderr, flush=True))
    finally:
        client.close()
        cluster.close()
        shutil.rmtree(tmp, ignore_errors=True)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "fit.json").write_text(json.dumps(history, indent=1))
    if not presets.exists():
        shutil.copy(fit.PRESETS, presets)  # the other presets, kept beside the fitted one
    fit.write_presets(best, presets)
    print(f"wrote {presets}: {best}", file=sys.stderr)
