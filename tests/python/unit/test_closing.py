"""Closing FMU instances after a failure: every instance is closed, the first error of a close
is raised after all of them, and none is raised when the caller already has its own (on stand-in
instances, without an FMU)."""

import pytest

from screen_fmu.errors import ScreenFmuError
from screen_fmu.slave import close_all


class Instance:
    def __init__(self, name, fails):
        self.name, self.fails, self.closed = name, fails, False

    def close(self, quietly=False):
        self.closed = True
        if self.fails and not quietly:
            raise ScreenFmuError(f"{self.name}: fmi2Terminate refused")


def test_every_instance_is_closed_and_the_first_failure_raised_after():
    instances = [Instance("screen", True), Instance("motor", True), Instance("third", False)]
    with pytest.raises(ScreenFmuError, match="^screen: fmi2Terminate refused$"):
        close_all(instances)
    assert all(i.closed for i in instances)


def test_quietly_after_the_callers_error_nothing_is_raised():
    instances = [Instance("screen", True), Instance("motor", False)]
    close_all(instances, quietly=True)
    assert all(i.closed for i in instances)
