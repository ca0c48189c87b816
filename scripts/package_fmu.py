"""Packages one FMU from cargo builds, one per platform: the modelDescription.xml that build.rs
generated (with its GUID, the same for every platform), the cdylib of each build under
binaries/<platform>/, documentation/index.html rendered from docs/fmu/<model>.html, and the
reference result of the default experiment, docs/fmu/<model>_ref.csv with its input
docs/fmu/<model>_in.csv, under documentation/ (so that any importer can check itself against it).

usage: package_fmu.py MODEL OUTPUT.fmu CARGO_MESSAGES...
"""

import html
import json
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

# Entries get this timestamp, so that the same inputs give the same bytes.
FIXED_DATE = (1980, 1, 1, 0, 0, 0)
# The FMI platform folder of a shared library, by its file name's ending.
PLATFORMS = {".so": "linux64", ".dll": "win64"}
# The reference result and its input, beside docs/fmu/<model>.html.
REFERENCE = ("_in.csv", "_ref.csv")


def build_outputs(model, messages):
    """The cdylib named MODEL, its platform and the OUT_DIR of its package's build script."""
    records = [json.loads(line) for line in Path(messages).read_text().splitlines() if line.startswith("{")]
    libraries = [
        (r["package_id"], f)
        for r in records
        if r.get("reason") == "compiler-artifact" and r["target"]["name"] == model and "cdylib" in r["target"]["kind"]
        for f in r["filenames"]
        if Path(f).suffix in PLATFORMS
    ]
    if len(libraries) != 1:
        sys.exit(f"expected one cdylib named {model} in {messages}, found {len(libraries)}")
    package_id, library = libraries[0]
    out_dirs = [
        r["out_dir"] for r in records if r.get("reason") == "build-script-executed" and r["package_id"] == package_id
    ]
    if len(out_dirs) != 1:
        sys.exit(f"expected one build-script run of {package_id} in {messages}, found {len(out_dirs)}")
    return Path(library), PLATFORMS[Path(library).suffix], Path(out_dirs[0])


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


def variable_table(title, rows):
    header = "".join(f"<th>{c}</th>" for c in ("name", "causality", "start", "unit", "description"))
    return f"<h2>{title}</h2>\n<table>\n<tr>{header}</tr>\n{rows}\n</table>"


def documentation(model, description_xml):
    """docs/fmu/page.html around the model's own docs/fmu/<model>.html, with its GUID and the
    tables of its variables from the modelDescription."""
    root = ET.fromstring(description_xml)
    tables = [
        variable_table("Interface", variable_rows(root, {"input", "output"})),
        variable_table("Parameters", variable_rows(root, {"parameter"})),
    ]
    body = (Path("docs/fmu") / f"{model}.html").read_text().rstrip("\n")
    body = body.replace("@GUID@", html.escape(root.get("guid"))).replace("@VARIABLES@", "\n\n".join(tables))
    page = (Path("docs/fmu") / "page.html").read_text()
    return page.replace("@MODEL@", html.escape(model)).replace("@BODY@", body)


def main(model, output, *messages):
    entries = {}
    descriptions = set()
    for m in messages:
        library, platform, out_dir = build_outputs(model, m)
        descriptions.add((out_dir / "modelDescription.xml").read_bytes())
        entries[f"binaries/{platform}/{model}{library.suffix}"] = library.read_bytes()
    if len(descriptions) != 1:
        sys.exit(f"the builds of {model} generated different modelDescriptions")
    description = descriptions.pop()
    entries["modelDescription.xml"] = description
    entries["documentation/index.html"] = documentation(model, description).encode()
    for suffix in REFERENCE:
        entries[f"documentation/{model}{suffix}"] = (Path("docs/fmu") / f"{model}{suffix}").read_bytes()
    write_archive(output, entries)


def write_archive(output, entries):
    """A zip of `entries` (name -> bytes), sorted and with fixed timestamps, written to a partial
    file first so that an interrupted run leaves no broken archive."""
    output = Path(output)
    partial = output.with_name(output.name + ".partial")
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as archive:
        for name in sorted(entries):
            info = zipfile.ZipInfo(name, FIXED_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            archive.writestr(info, entries[name])
    partial.replace(output)


if __name__ == "__main__":
    if sys.argv[1:2] in (["-h"], ["--help"]):
        print(__doc__.replace("usage: package_fmu.py", f"usage: {sys.argv[0]}"))
        sys.exit(0)
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
