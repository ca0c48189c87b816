"""Shared fixtures: the packaged FMU (made by scripts/build-fmus; a missing one fails the tests)."""

import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(__file__).resolve().parent / "data"


@pytest.fixture(scope="session")
def fmu_path():
    path = ROOT / "target" / "fmu" / "SuspendedScreen.fmu"
    assert path.exists(), f"{path} is missing: run scripts/build-fmus first"
    return str(path)
