"""What the FMU tests share: the packaged FMUs by name (made by scripts/build-fmus; a missing
one fails the test that needs it), the tests' data folder, and the packaging check both FMUs
pass."""

import pathlib
import zipfile

from fmpy import read_model_description
from fmpy.validation import validate_fmu

from screen_fmu.paths import FMU_DIR

DATA = pathlib.Path(__file__).resolve().parent / "data"


def built(name):
    path = FMU_DIR / f"{name}.fmu"
    assert path.exists(), f"{path} is missing: run scripts/build-fmus first"
    return str(path)


def check_package(path, identifier):
    """fmpy finds no problems; the archive holds the description, both binaries, the reference
    result of the default experiment with its input (test_simulate.py) and a documentation page
    that carries the GUID and names every parameter; the modelDescription of the archive; every
    variable described."""
    assert validate_fmu(path) == []
    with zipfile.ZipFile(path) as fmu:
        assert sorted(fmu.namelist()) == [
            f"binaries/linux64/{identifier}.so",
            f"binaries/win64/{identifier}.dll",
            f"documentation/{identifier}_in.csv",
            f"documentation/{identifier}_ref.csv",
            "documentation/index.html",
            "modelDescription.xml",
        ]
        page = fmu.read("documentation/index.html").decode()
    md = read_model_description(path)
    assert md.guid in page and "@" not in md.guid and md.guid.startswith("{")
    for v in md.modelVariables:
        assert v.description, f"{v.name} has a description"
        if v.causality == "parameter":
            assert f"<td>{v.name}</td>" in page, v.name
