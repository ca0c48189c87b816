"""The screen and the motor FMU coupled in the OSP co-simulation engine (libcosim, through its
Python package libcosimpy), from the system structure in scripts/osp/.

libcosim keeps time in integer nanoseconds, so the communication step is given in ns. Its
fixed-step algorithm is the same Jacobi scheme with a zero-order hold as `master`:
every slave steps over [t_k, t_k + h] with the inputs transferred at t_k. One difference: it
reads each output after its slave's step and passes it on at the next step, so a direct
feedthrough (the Kloss law's M(omega)) sees the speed of the previous communication point,
one step later than in `master`; the dq model has no feedthrough and the two agree.

    screen-fmu libcosim [--step-ns 1000000] [--stop 12] [--motor kloss|dq] [--feed F]

It needs libcosimpy, the extra `libcosim` of the package (pip install 'screen-fmu[libcosim]').
"""

import importlib
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from screen_fmu import checks, master
from screen_fmu.case import DRIVE_MODELS, record_fits
from screen_fmu.command_line import parser, simulated_time
from screen_fmu.errors import ScreenFmuError
from screen_fmu.paths import OSP_STRUCTURE, fmu_path
from screen_fmu.slave import check_start, start_values
from screen_fmu.summary import Summary

NS = "{http://opensimulationplatform.com/MSMI/OSPSystemStructure}"


def libcosimpy(name):
    """The module libcosimpy.`name`, imported when a run needs it (libcosimpy is an extra)."""
    return importlib.import_module(f"libcosimpy.{name}")


def last_error():
    """libcosim's message of its last error."""
    return libcosimpy("_internal").get_last_error_message()


def structure_with_step(step_ns, folder):
    """The system structure with its step set to `step_ns` and its sources the FMUs found
    (`paths.fmu_path` of each source's file name)."""
    tree = ET.parse(OSP_STRUCTURE)
    ET.register_namespace("", NS.strip("{}"))
    root = tree.getroot()
    # Seconds with nine decimals: libcosim turns them back into exactly step_ns nanoseconds.
    root.find(f"{NS}BaseStepSize").text = f"{step_ns / 1e9:.9f}"
    for sim in root.iter(f"{NS}Simulator"):
        sim.set("source", str(fmu_path(Path(sim.get("source")).stem).resolve()))
    path = Path(folder) / "OspSystemStructure.xml"
    tree.write(path, xml_declaration=True, encoding="utf-8")
    return path


class Execution:
    """A libcosim execution of the structure, with start values set by variable name."""

    def __init__(self, step_ns, screen_start=None, motor_start=None):
        logging = libcosimpy("CosimLogging")
        # The engine traces every FMI call by default; only its errors are of interest here.
        logging.log_output_level(logging.CosimLogLevel.ERROR)
        self.step_ns = int(checks.number("step_ns", step_ns, "ns", positive=True))
        # libcosim aborts the process when an FMU refuses a start value (an uncaught C++
        # exception), so each FMU is given its start values through fmpy first, where a refusal
        # is the FMU's own message.
        for model, start in (("SuspendedScreen", screen_start), ("InductionMotor", motor_start)):
            check_start(fmu_path(model), start or {})
        with tempfile.TemporaryDirectory() as folder:
            structure = str(structure_with_step(self.step_ns, folder))
            try:
                self.execution = libcosimpy("CosimExecution").CosimExecution.from_osp_config_file(structure)
            except AssertionError as e:
                raise ScreenFmuError(f"libcosim: {e}") from None
        self.observer = libcosimpy("CosimObserver").CosimObserver.create_last_value()
        self.execution.add_observer(self.observer)
        self.index = {name: self.execution.slave_index_from_instance_name(name) for name in ("screen", "motor")}
        self.vr = {
            name: {v.name.decode(): (v.reference, v.type) for v in self.execution.slave_variables(i)}
            for name, i in self.index.items()
        }
        for slave, start in (("screen", screen_start), ("motor", motor_start)):
            for key, value in (start or {}).items():
                self.set_initial(slave, key, value)

    def set_initial(self, slave, name, value):
        ref, kind = self.vr[slave][name]
        i = self.index[slave]
        CosimVariableType = libcosimpy("CosimEnums").CosimVariableType  # noqa: N806
        if kind == CosimVariableType.REAL.value:
            ok = self.execution.real_initial_value(i, ref, float(value))
        elif kind == CosimVariableType.INTEGER.value:
            ok = self.execution.integer_initial_value(i, ref, int(value))
        elif kind == CosimVariableType.BOOLEAN.value:
            ok = self.execution.boolean_initial_value(i, ref, bool(value))
        else:
            raise ValueError(f"cannot set {slave}.{name} of type {kind}")
        if not ok:
            raise ScreenFmuError(f"libcosim refused {slave}.{name} = {value}: {last_error()}")

    def reals(self, slave, names):
        refs = [self.vr[slave][n][0] for n in names]
        return list(self.observer.last_real_values(self.index[slave], refs))


def run(step_ns, stop_time, screen_start=None, motor_start=None, stop_when_reversed_after=None, progress=None):
    """Steps the coupled FMUs to `stop_time` (s), or until omega changes sign after
    `stop_when_reversed_after` s. Returns a master.Record with the columns of master.run."""
    step = checks.number("step_ns", step_ns, "ns", positive=True)
    n_steps = max(1, int(round(checks.number("stop", stop_time, "s", positive=True) * 1e9 / step)))
    record_fits(stop_time, step * 1e-9, n_steps)
    ex = Execution(step_ns, screen_start, motor_start)
    screen_names = master.screen_outputs(ex.vr["screen"])
    record = master.Record(["t", "M"] + screen_names + [f"drive_{n}" for n in master.DRIVE_OUTPUTS])
    reversal = None if stop_when_reversed_after is None else master.Reversal(stop_when_reversed_after)
    # The engine initializes the slaves in its first step and observes from then on: the record
    # starts at t = h, where the machine has not yet left its rest state measurably (1e-10 m).
    for k in range(1, n_steps + 1):
        if not ex.execution.step():
            raise ScreenFmuError(f"libcosim failed to step at {k * ex.step_ns} ns: {last_error()}")
        t = k * ex.step_ns * 1e-9
        screen = ex.reals("screen", screen_names)
        motor = ex.reals("motor", master.DRIVE_OUTPUTS)
        record.rows.append([t, motor[0]] + screen + motor)
        if reversal is not None and reversal.reached(t, screen[screen_names.index("omega")]):
            break
        if progress is not None:
            progress(t)
    return record


def main(argv=None, prog=None):
    p = parser(prog, __doc__)
    p.add_argument("--step-ns", type=int, default=1_000_000, help="communication step, integer ns")
    p.add_argument("--stop", type=float, default=12.0, help="stop time, s")
    p.add_argument("--motor", choices=["kloss", "dq"], default="dq")
    p.add_argument("--feed", type=float, help="feed mass / m_o (default: the screen FMU's)")
    a = p.parse_args(argv)
    screen = {} if a.feed is None else {"feed_ratio": a.feed}
    motor = {"drive_model": DRIVE_MODELS[a.motor], "t_off": 2 * a.stop}
    with simulated_time() as progress:
        record = run(a.step_ns, a.stop, screen, motor, progress=progress)
    summary = Summary.of(record, a.stop, {**start_values(fmu_path("SuspendedScreen")), **screen})
    s = summary.steady
    if s is None:
        print(f"steady: not measured: {summary.missing['steady']}")
    else:
        print(f"steady: A_x = {s.A_x:.5f} m  A_y = {s.A_y:.5f} m  omega = {s.omega:.3f} rad/s  k_p = {s.k_p:.3f}")
