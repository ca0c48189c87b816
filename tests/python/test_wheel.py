"""The wheel as a user gets it: built from the FMUs in target/fmu/ (scripts/build_wheel.py, what
`scripts/build-wheel --prebuilt` runs), installed with pip into a fresh venv (its dependencies
from PyPI), and run from a folder outside the checkout with no cargo on the PATH: the README's
example, `screen-fmu main --out DIR`, the carried FMUs' paths through fmpy, and a study that
needs the Rust toolchain refusing to run."""

import os
import re
import subprocess
import sys
import venv
import zipfile
from pathlib import Path

import pytest

from screen_fmu.paths import FMU_DIR, ROOT

SUMMARY = ("steady (13 s to 15 s): A_x = ", "start-up maxima: x = ", "coasting maxima: x = ", "coasting time: ")


def path_without_cargo():
    """The PATH's folders that hold no cargo."""
    return [d for d in os.environ["PATH"].split(os.pathsep) if d and not (Path(d) / "cargo").exists()]


@pytest.fixture(scope="module")
def installed(fmu_path, motor_path, tmp_path_factory):
    """The built wheel, and a run(args) in the venv it is installed in, from a folder of its own."""
    tmp = tmp_path_factory.mktemp("wheel")
    script = ROOT / "scripts" / "build_wheel.py"
    subprocess.run([sys.executable, str(script), str(FMU_DIR), str(tmp / "wheels")], check=True)
    (wheel,) = (tmp / "wheels").glob("*.whl")
    venv.create(tmp / "venv", with_pip=True)
    bin_dir = tmp / "venv" / "bin"
    pip = [str(bin_dir / "python"), "-m", "pip", "install", "--quiet", "--disable-pip-version-check"]
    subprocess.run([*pip, str(wheel)], check=True)
    work = tmp / "work"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "SCREEN_FMU_DIR", "VIRTUAL_ENV")}
    env["PATH"] = os.pathsep.join([str(bin_dir), *path_without_cargo()])

    def run(*args, check=True):
        return subprocess.run(args, cwd=work, env=env, capture_output=True, text=True, check=check, timeout=600)

    return wheel, run, work


def test_the_wheel_is_tagged_with_the_platforms_of_the_fmus_binaries(installed, fmu_path):
    wheel, _, _ = installed
    with zipfile.ZipFile(fmu_path) as fmu:
        win64 = any(n.startswith("binaries/win64/") for n in fmu.namelist())
    tags = wheel.name.removesuffix(".whl").split("-")[2:]
    assert tags[:2] == ["py3", "none"], wheel.name
    platforms = tags[2].split(".")
    assert re.fullmatch(r"manylinux_2_\d+_x86_64", platforms[0]), wheel.name
    assert platforms[1:] == (["win_amd64"] if win64 else []), wheel.name
    with zipfile.ZipFile(wheel) as z:
        carried = {n.removeprefix("screen_fmu/carried/") for n in z.namelist() if n.startswith("screen_fmu/carried/")}
    names = {
        "SuspendedScreen.fmu",
        "InductionMotor.fmu",
        "ScreenDrive.ssp",
        "paper.csv",
        "presets.csv",
        "feed_profile.csv",
    }
    assert carried == names | {"OspSystemStructure.xml"}


def test_the_readmes_example_runs_from_the_installed_wheel_without_cargo(installed):
    _, run, work = installed
    assert run("python", "-c", "import shutil; print(shutil.which('cargo'))").stdout.strip() == "None"
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S)
    out = run("python", "-c", blocks[0]).stdout
    for start in SUMMARY:
        assert start in out, out
    assert not (work / "out").exists(), "the example writes nothing"


def test_the_installed_command_runs_the_main_job(installed, tmp_path):
    _, run, _ = installed
    result = run("screen-fmu", "main", "--out", str(tmp_path / "main"))
    for start in SUMMARY:
        assert start in result.stdout, result.stdout
    assert (tmp_path / "main" / "main.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert re.search(r"screen-fmu main: took \d+\.\d s", result.stderr), result.stderr


def test_the_carried_fmus_are_found_inside_the_installed_package_and_load_in_fmpy(installed):
    _, run, _ = installed
    code = (
        "from fmpy import simulate_fmu\n"
        "from screen_fmu.paths import fmu_path, ssp_path, ROOT\n"
        "assert ROOT is None, ROOT\n"
        "for p in (fmu_path(), fmu_path('InductionMotor'), ssp_path()):\n"
        "    print(p)\n"
        "for model in ('SuspendedScreen', 'InductionMotor'):\n"
        "    print(model, len(simulate_fmu(str(fmu_path(model)), stop_time=0.05, output_interval=0.01)))\n"
    )
    lines = run("python", "-c", code).stdout.splitlines()
    for line, name in zip(lines, ("SuspendedScreen.fmu", "InductionMotor.fmu", "ScreenDrive.ssp")):
        assert Path(line).name == name and "site-packages/screen_fmu/carried" in line, lines
    assert lines[3:] == ["SuspendedScreen 6", "InductionMotor 6"], lines


def test_a_study_that_needs_cargo_says_so_and_does_nothing(installed):
    _, run, work = installed
    result = run("screen-fmu", "drive-curves", check=False)
    assert result.returncode == 2, result
    (line,) = result.stderr.splitlines()
    assert "needs a checkout of the project with the Rust toolchain" in line, line
    assert not (work / "out").exists()
