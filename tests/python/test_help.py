"""`--help` of every command and script prints its usage, naming the command as typed, within a
second, and builds, writes and runs nothing: the checkout's git status and the build folders
are the same after it."""

import subprocess
import sys
import time
from pathlib import Path

import pytest

from screen_fmu.command_line import COMMANDS
from screen_fmu.paths import ROOT

SCREEN_FMU = str(Path(sys.executable).parent / "screen-fmu")
BASH = ["main", "build-fmus", "setup", "valgrind", "wine-tests", "long-run", "fuzz", "build-wheel", "scaling"]
PYTHON = ["write_ssp.py", "check_repository.py", "package_fmu.py", "build_wheel.py"]
# (the command as typed, the start of its usage line)
TYPED = (
    [([SCREEN_FMU, "--help"], "usage: screen-fmu COMMAND")]
    + [([SCREEN_FMU, c.name, "--help"], f"usage: screen-fmu {c.name} ") for c in COMMANDS]
    + [([f"scripts/{s}", "--help"], f"usage: scripts/{s}") for s in BASH]
    + [([sys.executable, f"scripts/{s}", "--help"], f"usage: scripts/{s}") for s in PYTHON]
    + [([SCREEN_FMU, "main", "-h"], "usage: screen-fmu main "), (["scripts/main", "--stop", "3", "-h"], "usage: ")]
)
WATCHED = ("target/fmu", "target/wheels", "target/release", "out")


def state():
    """The checkout's git status and the files (with their times) of the folders a build writes."""
    status = subprocess.run(["git", "status", "--porcelain"], cwd=ROOT, capture_output=True, text=True, check=True)
    folders = [ROOT / folder for folder in WATCHED if (ROOT / folder).is_dir()]
    files = {(str(p), p.stat().st_mtime_ns) for folder in folders for p in folder.iterdir()}
    return status.stdout, files


@pytest.mark.parametrize("command, usage", TYPED, ids=[" ".join(c[0][-2:]) for c in TYPED])
def test_help_prints_the_usage_at_once_and_changes_nothing(command, usage):
    before = state()
    clock = time.perf_counter()
    result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=30)
    took = time.perf_counter() - clock
    assert result.returncode == 0, result
    assert any(line.startswith(usage) for line in result.stdout.splitlines()), result.stdout
    assert took < 1.0, f"{command}: {took:.2f} s"
    assert state() == before, command
