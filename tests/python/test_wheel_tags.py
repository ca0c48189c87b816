"""The wheel's platform tag from the FMUs' binaries (scripts/build_wheel.py), on synthetic FMUs:
the newest glibc symbol version of the linux64 libraries, win_amd64 only when every FMU holds
win64 binaries. Needs no built FMU."""

import importlib.util
import struct
import zipfile

import pytest

from screen_fmu.paths import ROOT

spec = importlib.util.spec_from_file_location("build_wheel", ROOT / "scripts" / "build_wheel.py")
build_wheel = importlib.util.module_from_spec(spec)
spec.loader.exec_module(build_wheel)


def elf(machine, *versions):
    """An ELF header's first bytes with e_machine `machine`, then the version names' strings."""
    header = b"\x7fELF\x02\x01\x01" + bytes(11) + struct.pack("<H", machine)
    return header + b"\0".join(f"GLIBC_2.{v}".encode() for v in versions)


def fmu(path, **binaries):
    with zipfile.ZipFile(path, "w") as z:
        for platform, data in binaries.items():
            z.writestr(f"binaries/{platform}/Model{'.so' if platform == 'linux64' else '.dll'}", data)
    return path


def test_the_tag_is_the_newest_glibc_and_win64_when_every_fmu_has_it(tmp_path):
    a = fmu(tmp_path / "a.fmu", linux64=elf(62, 2, 17, 34), win64=b"MZ")
    b = fmu(tmp_path / "b.fmu", linux64=elf(62, 35, 3), win64=b"MZ")
    assert build_wheel.platform_tag([a, b]) == "manylinux_2_35_x86_64.win_amd64"
    linux_only = fmu(tmp_path / "c.fmu", linux64=elf(62, 28))
    assert build_wheel.platform_tag([a, linux_only]) == "manylinux_2_34_x86_64"
    assert build_wheel.platform_tag([fmu(tmp_path / "d.fmu", linux64=elf(183, 17))]) == "manylinux_2_17_aarch64"


def test_fmus_without_linux64_binaries_in_common_are_refused(tmp_path):
    with pytest.raises(SystemExit, match="no linux64"):
        build_wheel.platform_tag([fmu(tmp_path / "w.fmu", win64=b"MZ")])
