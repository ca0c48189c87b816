"""The command line's answers to a user's mistakes, each one line on stderr and the exit status
2, before anything runs: an unknown command, a mistaken option, no FMU where the package looks
(with where it looked and the two ways to get one), a reduced reproduction over the committed
report. None needs the FMUs."""

import os
import subprocess
import sys

import pytest

from screen_fmu.paths import ROOT

MISTAKES = [
    (["nope"], {}, ["no command 'nope'", "main, reproduce"]),
    (["main", "--stop", "ten"], {}, ["screen-fmu main: error: argument --stop: invalid float value: 'ten'"]),
    (["main", "--bogus"], {}, ["unrecognized arguments: --bogus", "screen-fmu main --help"]),
    (
        ["main"],
        {"SCREEN_FMU_DIR": "/nonexistent/fmus"},
        ["SuspendedScreen.fmu not found (looked in /nonexistent/fmus)", "scripts/build-fmus", "pip install the wheel"],
    ),
    (
        ["reproduce", "--reduced", "--doc", "docs/paper-reproduction.md"],
        {},
        ["--reduced does not replace the committed report docs/paper-reproduction.md"],
    ),
]


@pytest.mark.parametrize("args, env, texts", MISTAKES, ids=[" ".join(m[0]) for m in MISTAKES])
def test_a_mistake_is_one_line_and_status_2(args, env, texts, tmp_path):
    before = subprocess.run(["git", "status", "--porcelain"], cwd=ROOT, capture_output=True, text=True).stdout
    command = [sys.executable, "-m", "screen_fmu", *args]
    result = subprocess.run(command, cwd=ROOT, env=os.environ | env, capture_output=True, text=True, timeout=60)
    assert result.returncode == 2, result
    assert result.stdout == ""
    (line,) = result.stderr.splitlines()
    for text in texts:
        assert text in line, line
    after = subprocess.run(["git", "status", "--porcelain"], cwd=ROOT, capture_output=True, text=True).stdout
    assert after == before


def test_no_command_prints_the_commands_and_status_2():
    result = subprocess.run([sys.executable, "-m", "screen_fmu"], capture_output=True, text=True, timeout=60)
    assert result.returncode == 2
    assert result.stderr.startswith("usage: screen-fmu COMMAND") and "fmu-speed" in result.stderr
