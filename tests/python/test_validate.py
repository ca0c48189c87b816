"""fmpy's checks of the modelDescription and of the packaging."""

import subprocess
import sys
import zipfile

from conftest import ROOT
from fmpy import read_model_description
from fmpy.validation import validate_fmu


def test_fmpy_finds_no_problems(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_the_fmu_holds_the_description_library_and_documentation(fmu_path):
    with zipfile.ZipFile(fmu_path) as fmu:
        assert sorted(fmu.namelist()) == [
            "binaries/linux64/SuspendedScreen.so",
            "binaries/win64/SuspendedScreen.dll",
            "documentation/index.html",
            "modelDescription.xml",
        ]
        page = fmu.read("documentation/index.html").decode()
    md = read_model_description(fmu_path)
    assert md.guid in page
    for v in md.modelVariables:
        if v.causality == "parameter":
            assert f"<td>{v.name}</td>" in page, v.name
    assert "@" not in md.guid and md.guid.startswith("{")


def test_packaging_is_reproducible(fmu_path, tmp_path):
    messages = [ROOT / "target" / "fmu" / f"SuspendedScreen{platform}.cargo.json" for platform in ("", ".win64")]
    copies = [tmp_path / "a.fmu", tmp_path / "b.fmu"]
    for copy in copies:
        subprocess.run([sys.executable, "scripts/package_fmu.py", "SuspendedScreen", copy, *messages], cwd=ROOT, check=True)
    original = open(fmu_path, "rb").read()
    assert copies[0].read_bytes() == copies[1].read_bytes() == original


def test_the_version_has_its_changelog_entry(fmu_path):
    changelog = (ROOT / "CHANGELOG.md").read_text()
    for path in (fmu_path, ROOT / "target" / "fmu" / "InductionMotor.fmu"):
        version = read_model_description(str(path)).version
        assert f"\n## {version}\n" in changelog, f"{path}: version {version} has no section in CHANGELOG.md"
