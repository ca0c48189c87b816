"""Writes the coupled pair as an SSP 1.0 package: the SuspendedScreen and InductionMotor FMUs
(target/fmu/), motor.M -> screen.M and screen.omega -> motor.omega, the default experiment of
the main job, and the paper's ten steady cases as parameter sets (resources/paper-<m_n>-<feed>.ssv,
the start values of the main job's scenarios of the same names, `screen_fmu.scenarios`; the
system binds the main job's default case, the one of the screen FMU's default m_n and
feed_ratio). The system also carries OMSimulator's own annotation (SSP 1.0 allows a tool's
annotations): without a master algorithm named there OMSimulator refuses to import the system;
it names the fixed-step master at STEP.
"""

import argparse
import sys
import xml.etree.ElementTree as ET
import zipfile
from xml.sax.saxutils import quoteattr

from package_fmu import write_archive
from screen_fmu.paths import fmu_path
from screen_fmu.scenarios import PAPER_CASES, paper_name, scenario
from screen_fmu.slave import start_values

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
# The components: name, FMU, the inputs they take from the other (connected), and the outputs
# the system shows besides.
COMPONENTS = [
    ("screen", "SuspendedScreen", {"M": ("motor", "M")}, ["omega", "x", "y", "alpha", "phi"]),
    ("motor", "InductionMotor", {"omega": ("screen", "omega")}, ["M", "I_s"]),
]
# Long enough for the default switch-off at 15 s and the coasting after it (34.4 s, docs/coupling.md).
STOP_TIME = 50.0
# The communication step an importer should take (fmpy.ssp's default, stop time / 100, is far
# too long for the start-up): 1 ms, with which fmpy.ssp agrees with the fmpy master within 0.5 %.
STEP = 1e-3
OMS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"

# The system's description in the SSD.
SYSTEM = "The suspended screen driven by its induction motor: the moment-speed loop closed between the two FMUs"


def default_case():
    """The name of the paper's case of the screen FMU's default m_n and feed_ratio."""
    start = start_values(fmu_path("SuspendedScreen"))
    return paper_name(start["m_n"], start["feed_ratio"])


def model_description(fmu):
    with zipfile.ZipFile(fmu_path(fmu)) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


def variables(root):
    """name -> (type element, its unit or None)."""
    return {v.get("name"): (v[0].tag, v[0].get("unit")) for v in root.iter("ScalarVariable")}


def connector(name, kind, unit):
    unit_attribute = f" unit={quoteattr(unit)}" if unit else ""
    return f'<ssd:Connector name="{name}" kind="{kind}"><ssc:Real{unit_attribute}/></ssd:Connector>'


def units(roots, used):
    """The ssd:Units of the units the connectors use, with the base units of the FMUs."""
    lines = []
    for name in sorted(used):
        unit = next(u for r in roots for u in r.iter("Unit") if u.get("name") == name)
        base = unit.find("BaseUnit")
        exponents = "".join(f" {k}={quoteattr(v)}" for k, v in sorted(base.attrib.items())) if base is not None else ""
        lines.append(f"    <ssc:Unit name={quoteattr(name)}><ssc:BaseUnit{exponents}/></ssc:Unit>")
    return "\n".join(lines)


def component(name, fmu, inputs, outputs, root):
    """The ssd:Component of one FMU, its connections (to the other components and to the system's
    outputs), the system's output connectors it shows and the units its connectors use."""
    types = variables(root)
    used = set()
    for v in [*inputs, *outputs]:
        if types[v][0] != "Real":
            sys.exit(f"{fmu}.{v} is not a Real")
        used.update({types[v][1]} - {None})
    connectors = [connector(v, "input", types[v][1]) for v in inputs]
    connectors += [connector(v, "output", types[v][1]) for v in outputs]
    connections = [
        f'<ssd:Connection startElement="{source}" startConnector="{output}" '
        f'endElement="{name}" endConnector="{v}"/>'
        for v, (source, output) in inputs.items()
    ]
    shown = []
    for v in outputs:
        shown.append(connector(f"{name}_{v}", "output", types[v][1]))
        connections.append(f'<ssd:Connection startElement="{name}" startConnector="{v}" endConnector="{name}_{v}"/>')
    element = (
        f'      <ssd:Component name="{name}" source="resources/{fmu}.fmu" type="application/x-fmu-sharedlibrary">\n'
        "        <ssd:Connectors>\n" + "".join(f"          {c}\n" for c in connectors) + "        </ssd:Connectors>\n"
        "      </ssd:Component>\n"
    )
    return element, connections, shown, used


def system_description():
    roots = {fmu: model_description(fmu) for _, fmu, _, _ in COMPONENTS}
    used = set()
    elements, connections, shown = [], [], []
    for name, fmu, inputs, outputs in COMPONENTS:
        element, its_connections, its_shown, its_units = component(name, fmu, inputs, outputs, roots[fmu])
        elements.append(element)
        connections += its_connections
        shown += its_shown
        used |= its_units
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="{SSD}" xmlns:ssc="{SSC}" xmlns:oms="{OMS}" version="1.0" name="ScreenDrive">
  <!-- Every connector declared here is connected: fmpy 0.3.32's SSP reader gives a declared but
       unconnected input the source of the connection read before it, so the screen's inputs
       Q_x and Q_y (left at their start values) are not declared. The system's outputs show the
       quantities of the main job's summary. -->
  <ssd:System name="ScreenDrive" description="{SYSTEM}">
    <ssd:Connectors>
{"".join(f"      {c}{chr(10)}" for c in shown)}    </ssd:Connectors>
    <!-- The paper's ten steady cases are the parameter sets resources/paper-<m_n>-<feed>.ssv
         (m_n 11 or 20 kg; feed 0.001, 0.1, 0.2, 0.3 or 0.4 of m_o): bind another to run it. -->
    <ssd:ParameterBindings>
      <ssd:ParameterBinding source="resources/{default_case()}.ssv"/>
    </ssd:ParameterBindings>
    <ssd:Elements>
{"".join(elements)}    </ssd:Elements>
    <ssd:Connections>
{"".join(f"      {c}{chr(10)}" for c in connections)}    </ssd:Connections>
    <ssd:Annotations>
      <ssc:Annotation type="org.openmodelica">
        <oms:Annotations>
          <oms:SimulationInformation>
            <oms:FixedStepMaster description="oms-ma" stepSize="{STEP:g}"/>
          </oms:SimulationInformation>
        </oms:Annotations>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>
  <ssd:Units>
{units(roots.values(), used)}
  </ssd:Units>
  <ssd:DefaultExperiment startTime="0" stopTime="{STOP_TIME:g}"/>
</ssd:SystemStructureDescription>
"""


def parameter(name, value):
    kind = "Integer" if isinstance(value, int) else "Real"
    return f'    <ssv:Parameter name="{name}"><ssv:{kind} value="{value!r}"/></ssv:Parameter>\n'


def parameter_set(case):
    """The start values of the main job's scenario `case`, by component."""
    start = scenario(case).resolved(start_values(fmu_path("InductionMotor")))
    values = {"screen": start.screen_values(), "motor": start.motor_values()}
    lines = [parameter(f"{c}.{k}", v) for c in values for k, v in sorted(values[c].items())]
    return (
        f'<?xml version="1.0" encoding="UTF-8"?>\n<ssv:ParameterSet xmlns:ssv="{SSV}" version="1.0" name="{case}">\n'
        f"  <ssv:Parameters>\n{''.join(lines)}  </ssv:Parameters>\n</ssv:ParameterSet>\n"
    )


def main(output):
    entries = {"SystemStructure.ssd": system_description().encode()}
    for _, fmu, _, _ in COMPONENTS:
        entries[f"resources/{fmu}.fmu"] = fmu_path(fmu).read_bytes()
    for m_n, feed in PAPER_CASES:
        case = paper_name(m_n, feed)
        entries[f"resources/{case}.ssv"] = parameter_set(case).encode()
    write_archive(output, entries)


if __name__ == "__main__":
    p = argparse.ArgumentParser(
        prog=sys.argv[0], description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("output", metavar="OUTPUT.ssp", help="the SSP to write")
    main(p.parse_args().output)
