"""One FMU instance addressed by variable names (`Slave`), its Real variables as fixed ctypes
arrays (`Port`), a held speed in the screen's place (`Held`), and the FMUs' start values as
their modelDescriptions give them (`start_values`, the one reader of defaults)."""

import functools
import shutil
import time
import types

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2Integer, fmi2Real, fmi2ValueReference


@functools.cache
def start_values(path):
    """The start values of the FMU at `path` by variable name, as its modelDescription gives them."""
    kinds = {"Real": float, "Integer": int, "Enumeration": int, "Boolean": lambda v: v == "true"}
    md = read_model_description(str(path))
    return types.MappingProxyType(
        {v.name: kinds[v.type](v.start) for v in md.modelVariables if v.start is not None and v.type in kinds}
    )


class Slave:
    """One FMU instance, addressed by variable names."""

    def __init__(self, path, name, start=None):
        path = str(path)
        self.md = read_model_description(path)
        self.unzipped = extract(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        for key, value in (start or {}).items():
            self.set(key, value)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.stepping = 0.0  # wall time spent in fmi2DoStep so far, s

    def set(self, name, value):
        vr = [self.vr[name]]
        kind = self.types[name]
        if kind == "Real":
            self.fmu.setReal(vr, [float(value)])
        elif kind in ("Integer", "Enumeration"):
            self.fmu.setInteger(vr, [int(value)])
        elif kind == "Boolean":
            self.fmu.setBoolean(vr, [bool(value)])
        else:
            raise ValueError(f"cannot set {kind} variable {name}")

    def refs(self, names):
        return [self.vr[n] for n in names]

    def get(self, refs):
        return self.fmu.getReal(refs)

    def step(self, t, h):
        clock = time.perf_counter()
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        self.stepping += time.perf_counter() - clock

    def port(self, names):
        """Fixed arrays for the variables `names`, read and written without new ctypes objects."""
        return Port(self.fmu, self.refs(names))

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)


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
