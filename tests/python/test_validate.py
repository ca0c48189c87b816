"""fmpy's checks of the modelDescription and of the packaging, its reproducibility and its version."""

import subprocess
import sys

from fmpy import read_model_description

from fmus import check_package
from screen_fmu.paths import FMU_DIR, MOTOR_FMU, ROOT


def test_fmpy_finds_no_problems_and_the_package_is_complete(fmu_path):
    check_package(fmu_path, "SuspendedScreen")


def test_packaging_is_reproducible(fmu_path, tmp_path):
    messages = [FMU_DIR / f"SuspendedScreen{platform}.cargo.json" for platform in ("", ".win64")]
    copies = [tmp_path / "a.fmu", tmp_path / "b.fmu"]
    for copy in copies:
        subprocess.run(
            [sys.executable, "scripts/package_fmu.py", "SuspendedScreen", copy, *messages], cwd=ROOT, check=True
        )
    original = open(fmu_path, "rb").read()
    assert copies[0].read_bytes() == copies[1].read_bytes() == original


def test_the_version_has_its_changelog_entry(fmu_path):
    changelog = (ROOT / "CHANGELOG.md").read_text()
    for path in (fmu_path, MOTOR_FMU):
        version = read_model_description(str(path)).version
        assert f"\n## {version}\n" in changelog, f"{path}: version {version} has no section in CHANGELOG.md"
