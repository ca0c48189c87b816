"""One FMU instance addressed by variable names (`Slave`), its Real variables as fixed ctypes
arrays (`Port`), a held speed in the screen's place (`Held`), and the FMUs' start values as
their modelDescriptions give them (`start_values`, the one reader of defaults)."""

import contextlib
import functools
import os
import shutil
import sys
import time
import types
from ctypes import byref

from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Integer,
    fmi2Real,
    fmi2ValueReference,
)
from fmpy.logging import addLoggerProxy

from screen_fmu import checks
from screen_fmu.errors import ScreenFmuError
from screen_fmu.layout import Layout

LABELS = ("OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING")


@functools.cache
def start_values(path):
    """The start values of the FMU at `path` by variable name, as its modelDescription gives them."""
    kinds = {"Real": float, "Integer": int, "Enumeration": int, "Boolean": lambda v: v == "true"}
    md = read_model_description(str(path))
    return types.MappingProxyType(
        {v.name: kinds[v.type](v.start) for v in md.modelVariables if v.start is not None and v.type in kinds}
    )


@functools.cache
def layout(path):
    """The feed's layout of the SuspendedScreen FMU at `path` (`layout.Layout`), from its variables."""
    return Layout.of(v.name for v in read_model_description(str(path)).modelVariables)


class Slave:
    """One FMU instance, addressed by variable names. Start values are checked against the
    modelDescription (`checks.start_values`) before the FMU sees them; what the instance logs is
    kept (`messages`), and a call it refuses raises a `ScreenFmuError` that carries its reason."""

    def __init__(self, path, name, start=None):
        path = str(path)
        if not os.path.isfile(path):
            raise ScreenFmuError(f"{path}: no such FMU file")
        self.md = read_model_description(path)
        self.model = self.md.coSimulation.modelIdentifier
        variables = {v.name: v for v in self.md.modelVariables}
        start = checks.start_values(self.model, variables, dict(start or {}))
        self.vr = {n: v.valueReference for n, v in variables.items()}
        self.types = {n: v.type for n, v in variables.items()}
        self.messages = []  # (status label, text) of what the instance logged
        self.failed = False  # the instance refused a call: it is only freed
        self.stepping = 0.0  # wall time spent in fmi2DoStep so far, s
        self.unzipped = extract(path)
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=self.model,
            instanceName=name,
        )
        self.callbacks = self._callbacks()
        try:
            self.fmu.instantiate(callbacks=self.callbacks)
        except Exception:
            shutil.rmtree(self.unzipped, ignore_errors=True)
            reasons = "; ".join(text for _, text in self.messages) or "fmi2Instantiate failed"
            raise ScreenFmuError(f"{self.model}.fmu: {reasons}") from None
        try:
            with self.refusal():
                self.fmu.setupExperiment(startTime=0.0)
            for key, value in start.items():
                self.set(key, value)
            with self.refusal():
                self.fmu.enterInitializationMode()
                self.fmu.exitInitializationMode()
        except BaseException:
            self.close(quietly=True)
            raise

    def _callbacks(self):
        """The FMI callbacks with a logger that keeps the instance's messages (printing warnings
        to stderr) and fmpy's formatting of their arguments."""

        def log(_environment, _instance, status, _category, message):
            label = LABELS[status] if 0 <= status < len(LABELS) else str(status)
            text = message.decode("utf-8", "replace")
            self.messages.append((label, text))
            if label == "WARNING":
                print(f"{self.model}: [WARNING] {text}", file=sys.stderr)

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(callbacks))
        return callbacks

    @contextlib.contextmanager
    def refusal(self):
        """Turns an FMI call's failure into a ScreenFmuError with the reasons the instance
        logged since the context began (or fmpy's description of the failed call)."""
        logged = len(self.messages)
        try:
            yield
        except FMICallException as e:
            self.failed = True
            reasons = [text for label, text in self.messages[logged:] if label in ("ERROR", "FATAL", "DISCARD")]
            raise ScreenFmuError(f"{self.model}.fmu: {'; '.join(reasons) or e}") from None

    def set(self, name, value):
        vr = [self.vr[name]]
        kind = self.types[name]
        with self.refusal():
            if kind == "Real":
                self.fmu.setReal(vr, [float(value)])
            elif kind in ("Integer", "Enumeration"):
                self.fmu.setInteger(vr, [int(value)])
            elif kind == "Boolean":
                self.fmu.setBoolean(vr, [bool(value)])
            else:
                raise ScreenFmuError(f"{self.model}.fmu: cannot set {kind} variable {name}")

    def refs(self, names):
        return [self.vr[n] for n in names]

    def get(self, refs):
        with self.refusal():
            return self.fmu.getReal(refs)

    def step(self, t, h):
        clock = time.perf_counter()
        with self.refusal():
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        self.stepping += time.perf_counter() - clock

    def port(self, names):
        """Fixed arrays for the variables `names`, read and written without new ctypes objects."""
        return Port(self.fmu, self.refs(names))

    def close(self, quietly=False):
        """Terminates (unless the instance failed) and frees the instance. `quietly`, after an
        error of the caller's: a failure here is not raised, so that it cannot hide that one."""
        try:
            if not self.failed:
                with self.refusal():
                    self.fmu.terminate()
        except ScreenFmuError:
            if not quietly:
                raise
        finally:
            self.fmu.freeInstance()
            shutil.rmtree(self.unzipped, ignore_errors=True)


def close_all(slaves, quietly=False):
    """Closes every one of `slaves`, all of them even if one fails (its error raised after,
    unless `quietly`)."""
    first = None
    for slave in slaves:
        try:
            slave.close(quietly)
        except ScreenFmuError as e:
            first = first or e
    if first is not None:
        raise first


def check_start(path, start):
    """The FMU at `path` instantiated and initialized with the start values `start`, then
    freed: its ScreenFmuError if it refuses them (for engines that cannot report a refusal)."""
    Slave(path, "check", start).close()


class Port:
    """Some Real variables of one FMU with their ctypes arrays made once: the master's per-step
    calls then cost the FMU's work and little of Python's."""

    def __init__(self, fmu, refs):
        n = len(refs)
        self.fmu, self.n = fmu, n
        self.vr = (fmi2ValueReference * n)(*refs)
        self.order = (fmi2Integer * n)(*([1] * n))
        self.values = (fmi2Real * n)()

    def get(self):
        self.fmu.fmi2GetReal(self.fmu.component, self.vr, self.n, self.values)
        return list(self.values)

    def set(self, values):
        self.values[:] = values
        self.fmu.fmi2SetReal(self.fmu.component, self.vr, self.n, self.values)

    def derivatives(self):
        """The first time derivatives of the (output) variables."""
        self.fmu.fmi2GetRealOutputDerivatives(self.fmu.component, self.vr, self.n, self.order, self.values)
        return list(self.values)

    def set_derivatives(self, values):
        """The first time derivatives of the (input) variables over the next step."""
        self.values[:] = values
        self.fmu.fmi2SetRealInputDerivatives(self.fmu.component, self.vr, self.n, self.order, self.values)


class Held:
    """A vibrator speed held constant in the screen's place: runs a drive alone."""

    def __init__(self, omega):
        self.vr = {"omega": None}
        self.omega = float(omega)

    def port(self, names):
        return HeldPort(self.omega, len(names))

    def step(self, t, h):
        pass


class HeldPort:
    """The held speed read as a port (constant, so its derivative is zero); what is written to it
    goes nowhere."""

    def __init__(self, omega, n):
        self.omega, self.n = omega, n

    def get(self):
        return [self.omega] * self.n

    def derivatives(self):
        return [0.0] * self.n

    def set(self, values):
        pass

    set_derivatives = set
