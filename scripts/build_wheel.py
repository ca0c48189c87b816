"""Writes the wheel of the package screen_fmu that carries the FMUs, the SSP and the data the
package reads (scripts/build-wheel runs it after scripts/build-fmus):

- a copy of python/, pyproject.toml and README.md in a temporary folder, with the carried files
  in python/screen_fmu/carried/: SuspendedScreen.fmu, InductionMotor.fmu and ScreenDrive.ssp
  from FMU_DIR, data/paper.csv, data/presets.csv, data/feed_profile.csv and scripts/osp/OspSystemStructure.xml;
- its wheel (pip wheel), tagged py3-none-PLATFORMS, where PLATFORMS are those every FMU holds
  binaries for: its linux64 library as manylinux_2_N_<machine>, N the newest glibc symbol
  version the libraries need, and win_amd64 for binaries/win64; written to WHEEL_DIR in place
  of any wheel of the same version.
"""

import argparse
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FMUS = ("SuspendedScreen.fmu", "InductionMotor.fmu")
SSP = "ScreenDrive.ssp"
DATA = ("data/paper.csv", "data/presets.csv", "data/feed_profile.csv", "scripts/osp/OspSystemStructure.xml")
SOURCES = ("python", "pyproject.toml", "README.md")
# ELF e_machine -> the machine in a manylinux tag
MACHINES = {62: "x86_64", 183: "aarch64"}


def linux_tag(library):
    """manylinux_2_N_<machine> of an ELF shared library's bytes (N: the newest GLIBC_2.N it needs)."""
    if library[:4] != b"\x7fELF":
        raise SystemExit("a linux64 binary that is not an ELF file")
    machine = MACHINES[struct.unpack_from("<H", library, 18)[0]]
    versions = [int(v) for v in re.findall(rb"GLIBC_2\.(\d+)", library)] or [17]
    return f"manylinux_2_{max(versions)}_{machine}"


def platforms(fmu):
    """The wheel platform tags of the binaries in the FMU at `fmu`, by FMI platform folder."""
    found = {}
    with zipfile.ZipFile(fmu) as z:
        for name in z.namelist():
            if name.startswith("binaries/linux64/") and name.endswith(".so"):
                found["linux64"] = linux_tag(z.read(name))
            elif name.startswith("binaries/win64/") and name.endswith(".dll"):
                found["win64"] = "win_amd64"
    return found


def platform_tag(fmus):
    """The compressed platform tag of the platforms every FMU serves (the newest glibc of all)."""
    each = [platforms(f) for f in fmus]
    common = set.intersection(*(set(p) for p in each))
    if "linux64" not in common:
        raise SystemExit("the FMUs hold no linux64 binaries in common")
    linux = max((p["linux64"] for p in each), key=lambda t: int(t.split("_")[2]))
    return ".".join([linux] + (["win_amd64"] if "win64" in common else []))


def stage(fmu_dir, folder):
    """The package's sources and the carried files in `folder`."""
    for source in SOURCES:
        path = ROOT / source
        if path.is_dir():
            shutil.copytree(path, folder / source, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        else:
            shutil.copy(path, folder / source)
    carried = folder / "python" / "screen_fmu" / "carried"
    carried.mkdir()
    for name in (*FMUS, SSP):
        if not (fmu_dir / name).is_file():
            raise SystemExit(f"{fmu_dir / name} is missing: run scripts/build-fmus first")
        shutil.copy(fmu_dir / name, carried / name)
    for name in DATA:
        shutil.copy(ROOT / name, carried / Path(name).name)


def build(fmu_dir, wheel_dir):
    """The wheel's path in `wheel_dir`."""
    tag = platform_tag([fmu_dir / f for f in FMUS])
    with tempfile.TemporaryDirectory(prefix="screen-fmu-wheel-") as tmp:
        folder = Path(tmp) / "screen-fmu"
        folder.mkdir()
        stage(fmu_dir, folder)
        pure = Path(tmp) / "pure"
        pip = [sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--disable-pip-version-check"]
        subprocess.run([*pip, "--wheel-dir", str(pure), str(folder)], check=True)
        (wheel,) = pure.glob("*.whl")
        retag = [sys.executable, "-m", "wheel", "tags", "--remove", "--python-tag", "py3", "--abi-tag", "none"]
        subprocess.run([*retag, "--platform-tag", tag, str(wheel)], check=True, stdout=subprocess.DEVNULL)
        (tagged,) = pure.glob("*.whl")
        wheel_dir.mkdir(parents=True, exist_ok=True)
        version = "-".join(tagged.name.split("-")[:2])
        for older in wheel_dir.glob(f"{version}-*.whl"):  # of other tags: one wheel of a version
            older.unlink()
        return Path(shutil.copy(tagged, wheel_dir / tagged.name))


def main():
    p = argparse.ArgumentParser(
        prog=sys.argv[0], description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("fmu_dir", metavar="FMU_DIR", type=Path, help="the folder of the packaged FMUs and the SSP")
    p.add_argument("wheel_dir", metavar="WHEEL_DIR", type=Path, help="the folder to write the wheel to")
    args = p.parse_args()
    wheel = build(args.fmu_dir, args.wheel_dir)
    print(f"wrote {wheel} ({wheel.stat().st_size / 1e6:.1f} MB)")


if __name__ == "__main__":
    main()
