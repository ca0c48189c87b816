"""The SSP of the coupled pair (target/fmu/ScreenDrive.ssp, written by scripts/write_ssp.py)
through fmpy.ssp: it passes the SSP 1.0 schemas, declares the pair, the connections both ways,
the default experiment, OMSimulator's master annotation and the paper's ten cases as the main
job's start values; simulated over 12 s at its recommended step (1 ms) under its bound
parameter set, it gives the steady speed, the steady amplitudes and the start-up maxima of the
project's fmpy master (screen_fmu.master) within 0.5 %; the README and docs/platforms.md show
the fmpy.ssp call at the SSP's own step and stop time."""

import re
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import replace

import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd, read_ssv

from screen_fmu import open_pair
from screen_fmu.case import Steps
from screen_fmu.measure import amplitude_per_revolution
from screen_fmu.paths import FMU_DIR, MOTOR_FMU, ROOT
from screen_fmu.scenarios import PAPER_CASES, paper_name, scenario
from screen_fmu.slave import start_values

SSP = FMU_DIR / "ScreenDrive.ssp"
STOP, STEP, WINDOW = 12.0, 1e-3, 2.0
QUANTITIES = ["x", "y", "alpha", "phi", "omega"]
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
OMS = "{https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd}"


@pytest.fixture(scope="module")
def ssp():
    assert SSP.exists(), f"{SSP} is missing: run scripts/build-fmus first"
    return str(SSP)


def system_structure(ssp):
    """The SSD's root element and the archive's entries."""
    with zipfile.ZipFile(ssp) as z:
        return ET.fromstring(z.read("SystemStructure.ssd")), z.namelist()


def case_of(name):
    return scenario(name).resolved(start_values(MOTOR_FMU))


def measures(t, columns):
    """Steady speed and amplitudes over the last 2 s, start-up maxima |q - q(0)| over the run."""
    steady = t >= t[-1] - WINDOW - 1e-9
    phi = columns["phi"][steady]
    result = {"omega": float(np.mean(columns["omega"][steady]))}
    for q in ("x", "y"):
        result[f"A_{q}"] = amplitude_per_revolution(t[steady], phi, columns[q][steady])
    for q in ("x", "y", "alpha"):
        result[f"{q}_start_up"] = float(np.abs(columns[q] - columns[q][0]).max())
    return result


def test_the_ssp_declares_the_pair_its_experiment_and_the_papers_cases(ssp):
    ssd = read_ssd(ssp)  # validated against the SSP 1.0 schema
    assert [e.name for e in ssd.system.elements] == ["screen", "motor"]
    links = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections}
    assert {("motor", "M", "screen", "M"), ("screen", "omega", "motor", "omega")} <= links
    for element in ssd.system.elements:
        inputs = [c.name for c in element.connectors if c.kind == "input"]
        assert all(
            (element.name, i) in {(link[2], link[3]) for link in links} for i in inputs
        ), "every input is connected"
    root, names = system_structure(ssp)
    experiment = root.find(f"{SSD}DefaultExperiment")
    assert float(experiment.get("startTime")) == 0.0 and float(experiment.get("stopTime")) > 15.0
    assert {"resources/SuspendedScreen.fmu", "resources/InductionMotor.fmu"} <= set(names)
    master = root.find(f".//{OMS}FixedStepMaster")
    assert float(master.get("stepSize")) == STEP, "OMSimulator's fixed-step master at the recommended step"
    for m_n, feed in PAPER_CASES:
        case = paper_name(m_n, feed)
        parameters = read_ssv(ssp, resource=f"resources/{case}.ssv").parameters
        start = case_of(case)
        values = {"screen": start.screen_values(), "motor": start.motor_values()}
        expected = {f"{c}.{k}": v for c in values for k, v in values[c].items()}
        assert {p.name: type(expected[p.name])(p.value) for p in parameters} == expected, case


def test_fmpy_ssp_gives_the_results_of_the_fmpy_master(ssp):
    binding = read_ssd(ssp).system.parameterBindings[0]
    case = binding.source.removeprefix("resources/").removesuffix(".ssv")
    # fmpy.ssp steps while its summed time is below the stop time: half a step short of 12 s
    # stops it at 12 s, where the sum is a few rounding errors short.
    result = simulate_ssp(ssp, stop_time=STOP - STEP / 2, step_size=STEP, parameter_set=binding.parameterValues[0])
    # fmpy.ssp labels the outputs after a step with the step's start time.
    ssp_measures = measures(result["time"] + STEP, {q: result[f"screen.{q}"] for q in QUANTITIES})
    # fmpy.ssp holds the inputs over a step: the master without output derivatives.
    with open_pair(replace(case_of(case), steps=Steps.fixed(STEP, derivatives=False), stop=STOP)) as pair:
        record = pair.run()
    master_measures = measures(record.column("t"), {q: record.column(q) for q in QUANTITIES})
    assert result["time"][-1] + STEP == pytest.approx(STOP) and record.column("t")[-1] == pytest.approx(STOP)
    for quantity, value in master_measures.items():
        assert ssp_measures[quantity] == pytest.approx(value, rel=0.005), (quantity, ssp_measures, master_measures)


def test_the_readme_and_the_platforms_page_call_fmpy_ssp_at_the_ssps_own_step_and_stop_time(ssp):
    root, _ = system_structure(ssp)
    step = float(root.find(f".//{OMS}FixedStepMaster").get("stepSize"))
    stop = float(root.find(f"{SSD}DefaultExperiment").get("stopTime"))
    call = r'simulate_ssp\("target/fmu/ScreenDrive\.ssp", stop_time=([0-9.e+-]+), step_size=([0-9.e+-]+)\)'
    for page in ("README.md", "docs/platforms.md"):
        calls = re.findall(call, (ROOT / page).read_text())
        assert calls, f"{page} shows the fmpy.ssp call"
        assert all((float(t), float(h)) == (stop, step) for t, h in calls), (page, calls)
