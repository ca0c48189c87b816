"""Shared fixtures: the packaged FMUs (made by scripts/build-fmus; a missing one fails the tests
that use them, `fmus.built`)."""

import pytest

from fmus import built


@pytest.fixture(scope="session")
def fmu_path():
    return built("SuspendedScreen")


@pytest.fixture(scope="session")
def motor_path():
    return built("InductionMotor")
