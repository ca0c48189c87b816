"""Reproduces the paper through the SuspendedScreen FMU (fmpy, the InductionMotor FMU's Kloss
drive in the loop, on `screen_fmu.master`): its
ten steady cases, Tables 1-3, its conclusions 1-7, a sensitivity study of the parameters the
paper does not give and a least-squares calibration of a few of them; then, each timed on its
own, what sets the start-up maxima, the preset paper_fit (data/presets.csv, fitted by
`screen-fmu fit-preset`) against Tables 1-2 and the conclusions judged with it. The cases run in
parallel on Dask (a local cluster of processes unless --scheduler names one), with a progress
bar; results are cached per case (keyed by the case and the FMUs' hashes) under
OUT/reproduction-cache. Writes the report OUT/paper-reproduction.md and its figures in
OUT/figures/ (OUT: ./out unless --out names it); `--doc docs/paper-reproduction.md` in a
checkout replaces the committed report and its figures in docs/figures/, which a --reduced run
never does (the package `screen_fmu.reproduction` holds the plan, the cases and the sections).

    screen-fmu reproduce [--workers 2] [--scheduler ADDRESS] [--no-cache] [--reduced]
                         [--out DIR] [--doc PATH] [--figures DIR] [--fmu PATH] [--motor-fmu PATH]
"""

import shutil
import sys
import time
from pathlib import Path

from screen_fmu import paths
from screen_fmu.command_line import out_option, parser
from screen_fmu.errors import ScreenFmuError
from screen_fmu.reproduction import cache, report
from screen_fmu.reproduction.plan import Context
from screen_fmu.slave import start_values

# The committed report of the full run, in a checkout.
COMMITTED = "docs/paper-reproduction.md"


def parse(argv, prog=None):
    p = parser(prog, __doc__)
    p.add_argument("--workers", type=int, default=2, help="local worker processes (default 2)")
    p.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler")
    p.add_argument("--no-cache", action="store_true", help="run every case afresh")
    out_option(p, "the report, its figures and the cache")
    p.add_argument("--cache", type=Path, default=None, help="cache folder (default: OUT/reproduction-cache)")
    p.add_argument("--reduced", action="store_true", help="two steady cases, one transient, one half-turn (CI)")
    p.add_argument("--doc", type=Path, default=None, help="report path (default: OUT/paper-reproduction.md)")
    p.add_argument("--figures", type=Path, default=None, help="figure folder (default: figures/ beside the report)")
    p.add_argument("--fmu", type=Path, default=None, help="the SuspendedScreen FMU (default: the one found)")
    p.add_argument("--motor-fmu", type=Path, default=None, help="the InductionMotor FMU (its Kloss drive)")
    return p.parse_args(argv)


def report_path(args):
    """The report's path; a reduced run refused where it would replace the committed report."""
    doc = args.doc or args.out / "paper-reproduction.md"
    if args.reduced and paths.ROOT is not None and doc.resolve() == (paths.ROOT / COMMITTED).resolve():
        raise ScreenFmuError(f"--reduced does not replace the committed report {COMMITTED}: give --doc another path")
    return doc


def command_of(args):
    """The command line that makes this report again, as its header names it."""
    doc = "" if args.doc is None else f" --doc {args.doc}"
    return "screen-fmu reproduce" + (" --reduced" if args.reduced else "") + doc


def main(argv=None, prog=None):
    """Runs the plan, writes the report; returns what the sections found (and the run's meta)."""
    args = parse(argv, prog)
    clock = time.perf_counter()
    doc = report_path(args)
    fig_dir = args.figures or doc.parent / "figures"
    fmus = args.fmu or paths.fmu_path("SuspendedScreen"), args.motor_fmu or paths.fmu_path("InductionMotor")
    tmp, copies, fmu_sha = cache.private_copies(*fmus)
    client, cluster, fmu_ref = cache.make_client(args.scheduler, args.workers, copies)
    try:
        cache_dir = args.cache or args.out / "reproduction-cache"
        runner = cache.Runner(client, fmu_ref, "".join(fmu_sha), cache_dir, not args.no_cache)
        ctx = Context(runner, args.reduced, fig_dir, start_values(copies[0]), start_values(copies[1]))
        body, took, later = report.sections(ctx)
        workers = (
            f"scheduler {args.scheduler}" if args.scheduler else f"local cluster of {args.workers} worker processes"
        )
        meta = took | {"command": command_of(args), "workers": workers, "fmu_sha": fmu_sha, "later": later}
        doc.parent.mkdir(parents=True, exist_ok=True)
        doc.write_text("\n".join(report.header(ctx, meta) + body).rstrip("\n") + "\n")
        ctx.found.meta = meta
        wall = time.perf_counter() - clock
        print(f"wrote {doc} and {len(ctx.found.figures)} figures in {fig_dir} in {wall:.0f} s", file=sys.stderr)
        return ctx.found
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
        shutil.rmtree(tmp, ignore_errors=True)
