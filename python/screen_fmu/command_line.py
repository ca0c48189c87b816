"""The command line `screen-fmu`: one subcommand per job of the package, each a thin shell over
the package's functions.

    screen-fmu main [--scenario NAME|FILE] [--out DIR] ...   the main job
    screen-fmu COMMAND --help                                 a command's options

Each command is a module with `main(argv, prog)` that parses its own options with `parser`
below and runs; `COMMANDS` lists them, and the modules are imported only when their command
runs, so that `screen-fmu --help` answers at once. A new command is one line in `COMMANDS`,
e.g. a web explorer in the module `screen_fmu.explorer.serve`:

    Command("serve", "screen_fmu.explorer.serve", "the web explorer of the pair"),

A command writes under `--out` (default ./out of the current folder), never into the installed
package or a checkout unless an option names the place. A `ScreenFmuError` (a user's mistake,
a value an FMU refused, an FMU not found), a mistaken option and a module of an extra not
installed end the command with one line on stderr and the exit status 2; the time a command
took goes to stderr.
"""

import argparse
import contextlib
import importlib
import shutil
import sys
import time
from pathlib import Path
from typing import NamedTuple

from screen_fmu.errors import ScreenFmuError

PROG = "screen-fmu"
# The extra of the package that installs a module some commands import.
EXTRAS = {"dask": "reproduction", "distributed": "reproduction", "libcosimpy": "libcosim", "dash": "explorer"}
OUT = Path("out")  # the default --out, relative to the current folder


class Command(NamedTuple):
    name: str  # as typed after screen-fmu
    module: str  # the module whose main(argv, prog) runs it
    summary: str  # its line in screen-fmu --help


COMMANDS = [
    Command("main", "screen_fmu.main_job", "the main job: start-up, steady state, switch-off, coasting"),
    Command("reproduce", "screen_fmu.reproduction.command", "the paper reproduced through the FMUs (Dask)"),
    Command("fit-preset", "screen_fmu.reproduction.fit_command", "fits the preset paper_fit to the paper"),
    Command("start-up", "screen_fmu.studies.start_up", "the start-up with the three drive models"),
    Command(
        "communication-step",
        "screen_fmu.studies.communication_step",
        "the co-simulations against the monolithic run (checkout)",
    ),
    Command("drive-curves", "screen_fmu.studies.drive_curves", "the drive models' static curves (checkout)"),
    Command("work-precision", "screen_fmu.studies.work_precision", "the integrators' work and precision (checkout)"),
    Command("fmu-speed", "screen_fmu.studies.fmu_speed", "the screen FMU's real-time factors through fmpy"),
    Command("layout-convergence", "screen_fmu.studies.layout_convergence", "the figures against the feed layout"),
    Command("feed-profile", "screen_fmu.studies.feed_profile", "alpha's start-up maximum against the feed profile"),
    Command("libcosim", "screen_fmu.libcosim", "the pair on libcosim (the libcosim extra)"),
    Command("serve", "screen_fmu.explorer.serve", "the explorer: the pair from a local web page (the explorer extra)"),
]


class Parser(argparse.ArgumentParser):
    """argparse with its mistakes on one line: `PROG: error: MESSAGE (PROG --help lists the options)`."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} ({self.prog} --help lists the options)\n")


def parser(prog, doc):
    """A command's parser: its usage named `prog`, the module's docstring `doc` as its description."""
    return Parser(prog=prog, description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)


def out_option(p, what):
    """The option --out DIR (default ./out) for the files a command writes."""
    p.add_argument("--out", type=Path, default=OUT, help=f"folder for {what} (default: ./out)")


@contextlib.contextmanager
def simulated_time():
    """A progress callback `progress(t)` for a run: a tqdm line on stderr of the simulated time t
    and its rate (the real-time factor), moved at most once a simulated second."""
    from tqdm import tqdm

    layout = "{desc} {n:.1f} s in {elapsed} ({rate_fmt})"
    with tqdm(desc="simulated", unit="s", file=sys.stderr, bar_format=layout) as bar:
        times = [0.0, 0.0]  # shown, reached

        def progress(t):
            times[1] = t
            if t - times[0] >= 1.0:
                bar.update(t - times[0])
                times[0] = t

        yield progress
        bar.update(times[1] - times[0])


def checkout_with_cargo(prog):
    """The checkout the package runs from, for a command that runs cargo in it; a
    ScreenFmuError when there is none (an installed wheel) or no cargo on the PATH."""
    from screen_fmu.paths import ROOT

    if ROOT is None:
        raise ScreenFmuError(
            f"{prog} builds and runs the Rust code: it needs a checkout of the project with the Rust toolchain "
            "(an installed wheel carries only the FMUs); run it there from an editable install (scripts/setup)"
        )
    if shutil.which("cargo") is None:
        raise ScreenFmuError(f"{prog} runs cargo in {ROOT}: no cargo on the PATH (install the Rust toolchain, rustup)")
    return ROOT


def overview():
    width = max(len(c.name) for c in COMMANDS)
    lines = [f"  {c.name:<{width}}  {c.summary}" for c in COMMANDS]
    return (
        f"usage: {PROG} COMMAND [OPTIONS]   ({PROG} COMMAND --help lists a command's options)\n\n"
        "The suspended screen and its induction motor, FMI 2.0 Co-Simulation FMUs co-simulated from Python.\n\n"
        "commands:\n" + "\n".join(lines) + "\n"
    )


def run(argv):
    """Runs the command `argv[0]` with the options after it; returns the exit status."""
    if not argv:
        print(overview(), end="", file=sys.stderr)
        return 2
    if argv[0] in ("-h", "--help"):
        print(overview(), end="")
        return 0
    by_name = {c.name: c for c in COMMANDS}
    if argv[0] not in by_name:
        names = ", ".join(by_name)
        print(f"{PROG}: error: no command {argv[0]!r} (commands: {names})", file=sys.stderr)
        return 2
    prog = f"{PROG} {argv[0]}"
    module = importlib.import_module(by_name[argv[0]].module)
    clock = time.perf_counter()
    try:
        module.main(argv[1:], prog)
    except ScreenFmuError as e:
        print(f"{prog}: {' '.join(str(e).split())}", file=sys.stderr)
        return 2
    except ModuleNotFoundError as e:
        extra = EXTRAS.get((e.name or "").partition(".")[0])
        if extra is None:
            raise
        print(f"{prog}: needs {e.name}, of the extra {extra}: pip install 'screen-fmu[{extra}]'", file=sys.stderr)
        return 2
    print(f"{prog}: took {time.perf_counter() - clock:.1f} s", file=sys.stderr)
    return 0


def main():
    """The console script `screen-fmu`."""
    sys.exit(run(sys.argv[1:]))
