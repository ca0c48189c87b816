"""Packages one FMU from a cargo build: the modelDescription.xml that build.rs generated (with its
GUID), the cdylib, and documentation/index.html rendered from docs/fmu/<model>.html.

usage: package_fmu.py MODEL CARGO_MESSAGES OUTPUT.fmu
"""

import html
import json
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

# Entries get this timestamp, so that the same inputs give the same bytes.
FIXED_DATE = (1980, 1, 1, 0, 0, 0)


def build_outputs(model, messages):
    """The cdylib named MODEL and the OUT_DIR of its package's build script."""
    records = [json.loads(line) for line in Path(messages).read_text().splitlines() if line.startswith("{")]
    libraries = [
        (r["package_id"], f)
        for r in records
        if r.get("reason") == "compiler-artifact" and r["target"]["name"] == model and "cdylib" in r["target"]["kind"]
        for f in r["filenames"]
        if f.endswith(".so")
    ]
    if len(libraries) != 1:
        sys.exit(f"expected one cdylib named {model} in {messages}, found {len(libraries)}")
    package_id, library = libraries[0]
    out_dirs = [r["out_dir"] for r in records if r.get("reason") == "build-script-executed" and r["package_id"] == package_id]
    if len(out_dirs) != 1:
        sys.exit(f"expected one build-script run of {package_id} in {messages}, found {len(out_dirs)}")
    return Path(library), Path(out_dirs[0])


def variable_rows(root, causalities):
    """HTML table rows for the variables of the given causalities."""
    units = {u.get("name"): u for u in root.iter("Unit")}
    rows = []
    for v in root.iter("ScalarVariable"):
        if v.get("causality") not in causalities:
            continue
        kind = v[0]
        unit = kind.get("unit", "")
        display = kind.get("displayUnit")
        if display and unit in units:
            unit += f" (shown in {display})"
        cells = [v.get("name"), v.get("causality"), kind.get("start", ""), unit, v.get("description", "")]
        rows.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in cells) + "</tr>")
    return "\n".join(rows)


def documentation(model, description_xml):
    template = Path("docs/fmu") / f"{model}.html"
    root = ET.fromstring(description_xml)
    page = template.read_text()
    page = page.replace("@GUID@", html.escape(root.get("guid")))
    page = page.replace("@INTERFACE@", variable_rows(root, {"input", "output"}))
    page = page.replace("@PARAMETERS@", variable_rows(root, {"parameter"}))
    return page


def main(model, messages, output):
    library, out_dir = build_outputs(model, messages)
    description = (out_dir / "modelDescription.xml").read_bytes()
    entries = {
        "modelDescription.xml": description,
        f"binaries/linux64/{model}.so": library.read_bytes(),
        "documentation/index.html": documentation(model, description).encode(),
    }
    output = Path(output)
    partial = output.with_suffix(".fmu.partial")
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as fmu:
        for name in sorted(entries):
            info = zipfile.ZipInfo(name, FIXED_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            fmu.writestr(info, entries[name])
    partial.replace(output)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
