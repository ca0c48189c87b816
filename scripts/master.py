"""A fixed-step co-simulation master over fmpy: the screen FMU and a drive.

The drive moment and the vibrator speed form an algebraic loop across the FMU boundary. It is
broken the Jacobi way with a zero-order hold:

1. At each communication point t_k the screen goes first: its speed omega(t_k) is a state (no
   direct feedthrough from M), so it is known without the drive.
2. The drive reads omega(t_k) and gives M(t_k). The Kloss law has a direct feedthrough and
   answers M(omega(t_k)); the dq model's M depends on its fluxes only.
3. Both step over [t_k, t_k + h] with their inputs held at the t_k values (zero-order hold, no
   extrapolation: no input derivatives are set), independently of each other.

The error of the hold is of first order in h; scripts/cosim_study.py shows it against the
monolithic run (crates/induction-motor-fmu/examples/monolithic.rs). A drive is either an FMU
with input `omega` and output `M` (connected name to name) or a Python function of (t, omega).
"""

import shutil
from dataclasses import dataclass, field

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


class Slave:
    """One FMU instance, addressed by variable names."""

    def __init__(self, path, name, start=None):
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
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)


@dataclass
class Record:
    """Samples of the co-simulation, one row per communication point."""

    names: list
    rows: list = field(default_factory=list)

    def array(self):
        return np.array(self.rows)

    def column(self, name):
        return self.array()[:, self.names.index(name)]


SCREEN_OUTPUTS = ["x", "y", "alpha", "phi", "omega", "v_transport", "x_layer1", "x_layer2", "x_layer3", "x_layer4"]


def run(screen, drive, stop_time, step, stop_when_reversed_after=None, every=1, progress=None):
    """Steps `screen` (a Slave) and `drive` (a Slave or a function (t, omega) -> M) to
    `stop_time`, or until omega changes sign after `stop_when_reversed_after` seconds.
    Returns a Record of time, M, the screen's outputs and the drive's (if an FMU)."""
    out_refs = screen.refs(SCREEN_OUTPUTS)
    omega_index = SCREEN_OUTPUTS.index("omega")
    m_ref = screen.refs(["M"])
    drive_outputs = []
    if isinstance(drive, Slave):
        drive_outputs = [n for n in ("M", "I_s", "P_el") if n in drive.vr]
        drive_refs = drive.refs(drive_outputs)
        drive_omega = drive.refs(["omega"])
    record = Record(["t", "M"] + SCREEN_OUTPUTS + [f"drive_{n}" for n in drive_outputs])
    n_steps = int(round(stop_time / step))
    values = screen.get(out_refs)
    sense = 0.0
    for k in range(n_steps + 1):
        t = k * step
        omega = values[omega_index]
        if isinstance(drive, Slave):
            drive.fmu.setReal(drive_omega, [omega])
            drive_values = drive.get(drive_refs)
            moment = drive_values[0]
        else:
            drive_values = []
            moment = drive(t, omega)
        if k % every == 0:
            record.rows.append([t, moment] + list(values) + list(drive_values))
        if stop_when_reversed_after is not None and t >= stop_when_reversed_after:
            if sense == 0.0:
                sense = np.sign(omega)
            elif omega * sense <= 0.0:
                if k % every:
                    record.rows.append([t, moment] + list(values) + list(drive_values))
                break
        if k == n_steps:
            break
        screen.fmu.setReal(m_ref, [moment])
        screen.step(t, step)
        if isinstance(drive, Slave):
            drive.step(t, step)
        values = screen.get(out_refs)
        if progress is not None:
            progress(t + step)
    return record


def kloss(omega_s=-104.72, m_k=-60.0, s_k=0.25, t_off=None):
    """The static Kloss characteristic of MODEL.md as a Python drive, off after `t_off`."""

    def moment(t, omega):
        if t_off is not None and t >= t_off:
            return 0.0
        s = (omega_s - omega) / omega_s
        return 2.0 * m_k * s * s_k / (s * s + s_k * s_k)

    return moment
