"""Packages one FMU from cargo builds, one per platform: the modelDescription.xml that build.rs
generated (with its GUID, the same for every platform), the cdylib of each build under
binaries/<platform>/, documentation/index.html rendered from docs/fmu/<model>.html, and the
reference result of the default experiment, docs/fmu/<model>_ref.csv with its input
docs/fmu/<model>_in.csv, under documentation/ (so that any importer can check itself against it).

usage: package_fmu.py [--layout CxL] MODEL OUTPUT.fmu CARGO_MESSAGES...

With --layout, the builds are of MODEL's cdylib for that feed layout (SCREEN_LAYOUT): the FMU is
MODEL_CxL (its binaries so named), its page is MODEL's with the layout's, its input MODEL's, and
its reference result target/fmu/MODEL_CxL_ref.csv, the layout's own run of that input (made by
scripts/build-fmus; the FMU goes without one until it exists).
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
        cells = [
            v.get("name"),
            v.get("causality"),
            kind.get("start", ""),
            value_range(kind),
            unit,
            v.get("description", ""),
        ]
        rows.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in cells) + "</tr>")
    return "\n".join(rows)


def value_range(kind):
    """The declared range of a variable, `[min, max]` with an open side as -inf or inf; empty
    where it declares none (the FMU itself refuses what a range cannot say, with a message)."""
    low, high = kind.get("min"), kind.get("max")
    if low is None and high is None:
        return ""
    return f"[{low if low is not None else '-inf'}, {high if high is not None else 'inf'}]"


def variable_table(title, rows):
    header = "".join(f"<th>{c}</th>" for c in ("name", "causality", "start", "range", "unit", "description"))
    return f"<h2>{title}</h2>\n<table>\n<tr>{header}</tr>\n{rows}\n</table>"


# The paper's 4 × 4 as docs/fmu/SuspendedScreen.html describes it, and a layout's words for it.
PAPER_LAYOUT = ("four layers of four columns", "<code>p = (−d2, −d1, +d1, +d2)</code>")


def layout_words(layout):
    columns, layers = layout.split("x")
    return (
        f"{layers} layers of {columns} columns",
        f"the centres of {columns} equal segments of <code>riddle_length</code> about <code>d0</code>",
    )


def documentation(model, page_of, description_xml, layout=None):
    """docs/fmu/page.html around the page docs/fmu/<page_of>.html, with the FMU's name, its
    GUID, the tables of its variables from the modelDescription and, for a layout, its words."""
    root = ET.fromstring(description_xml)
    tables = [
        variable_table("Interface", variable_rows(root, {"input", "output"})),
        variable_table("Parameters", variable_rows(root, {"parameter"})),
    ]
    body = (Path("docs/fmu") / f"{page_of}.html").read_text().rstrip("\n")
    body = body.replace("@GUID@", html.escape(root.get("guid"))).replace("@VARIABLES@", "\n\n".join(tables))
    if layout:
        for paper, words in zip(PAPER_LAYOUT, layout_words(layout), strict=True):
            body = body.replace(paper, words)
    body = body.replace(f"<h1>{page_of}</h1>", f"<h1>{html.escape(model)}</h1>")
    page = (Path("docs/fmu") / "page.html").read_text()
    return page.replace("@MODEL@", html.escape(model)).replace("@BODY@", body)


def main(library_name, output, *messages, layout=None):
    model = f"{library_name}_{layout}" if layout else library_name
    entries = {}
    descriptions = set()
    for m in messages:
        library, platform, out_dir = build_outputs(library_name, m)
        descriptions.add((out_dir / "modelDescription.xml").read_bytes())
        entries[f"binaries/{platform}/{model}{library.suffix}"] = library.read_bytes()
    if len(descriptions) != 1:
        sys.exit(f"the builds of {model} generated different modelDescriptions")
    description = descriptions.pop()
    entries["modelDescription.xml"] = description
    entries["documentation/index.html"] = documentation(model, library_name, description, layout).encode()
    reference = {
        "_in.csv": Path("docs/fmu") / f"{library_name}_in.csv",
        "_ref.csv": Path("target/fmu") / f"{model}_ref.csv" if layout else Path("docs/fmu") / f"{model}_ref.csv",
    }
    for suffix in REFERENCE:
        if reference[suffix].exists() or not layout:
            entries[f"documentation/{model}{suffix}"] = reference[suffix].read_bytes()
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
    arguments = sys.argv[1:]
    if arguments[:1] in (["-h"], ["--help"]):
        print(__doc__.replace("usage: package_fmu.py", f"usage: {sys.argv[0]}"))
        sys.exit(0)
    chosen = None
    if arguments[:1] == ["--layout"] and len(arguments) > 1:
        chosen, arguments = arguments[1], arguments[2:]
    if len(arguments) < 3:
        sys.exit(__doc__)
    main(*arguments, layout=chosen)
