"""Checks of the repository itself, run by scripts/test after scripts/build-fmus:

- no build output is tracked (a path through a `target/` folder at any depth, or `out/`);
- no workspace crate depends on an FMU crate, a cdylib that exports fmi2* functions (linking
  one into another crate would export its FMI functions from there too; fuzz/ is its own
  workspace and exempt): the crates share code through the library crates instead;
- the README's layout names every crate under crates/ and every top-level folder;
- no Python function (python/, scripts/, tests/python/) and no `macro_rules!` body of the Rust
  sources is longer than MAX_LINES lines of code (blank and comment-only lines not counted, as
  clippy's `too_many_lines` counts a Rust function, which it checks at the same bound);
- no circle among the modules of a Rust crate: the modules under its `src/` (a folder with its
  submodules is one) and what each takes from the others by `crate::` paths in its code (not its
  comments), a name the crate's root re-exports counted as taken from the module it comes from.

It prints the problems found and exits 1 if there are any.
"""

import argparse
import ast
import json
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BUILD_OUTPUT = ("target", "out")
MAX_LINES = 60
PYTHON_FOLDERS = ("python/", "scripts/", "tests/python/")
MACRO = re.compile(r"^\s*(?:#\[macro_export\]\s*)?macro_rules!\s*(\w+)\s*\{", re.M)


def git_files():
    return subprocess.run(["git", "ls-files"], cwd=ROOT, check=True, capture_output=True, text=True).stdout.split()


def tracked_build_output(files):
    return [f"tracked build output: {f}" for f in files if set(Path(f).parts[:-1]) & set(BUILD_OUTPUT)]


def exports_fmi2(library):
    """Whether the shared library at `library` exports a function named fmi2*."""
    out = subprocess.run(["nm", "-D", "--defined-only", str(library)], check=True, capture_output=True, text=True)
    return any(line.split()[-1].startswith("fmi2") for line in out.stdout.splitlines() if line.strip())


def fmu_crates(packages, target_dir):
    """The workspace packages whose cdylib, as built, exports fmi2* functions."""
    crates = set()
    for package in packages:
        for target in package["targets"]:
            if "cdylib" not in target["crate_types"]:
                continue
            library = target_dir / "release" / f"lib{target['name'].replace('-', '_')}.so"
            if not library.exists():
                sys.exit(f"{library} is missing: run scripts/build-fmus first")
            if exports_fmi2(library):
                crates.add(package["name"])
    return crates


def dependencies_on_fmus():
    metadata = json.loads(
        subprocess.run(
            ["cargo", "metadata", "--no-deps", "--offline", "--format-version", "1"],
            cwd=ROOT,
            check=True,
            capture_output=True,
            text=True,
        ).stdout
    )
    members = set(metadata["workspace_members"])
    packages = [p for p in metadata["packages"] if p["id"] in members]
    fmus = fmu_crates(packages, Path(metadata["target_directory"]))
    return [
        f"{p['name']} depends on the FMU crate {d['name']} ({d['kind'] or 'normal'} dependency)"
        for p in packages
        for d in p["dependencies"]
        if d["name"] in fmus and d["name"] != p["name"]
    ]


def readme_layout():
    """The names the README's layout block lists (its lines' first words, without a trailing /)."""
    text = (ROOT / "README.md").read_text()
    section = re.search(r"^## Layout\n(.*?)(?=^## |\Z)", text, re.S | re.M)
    block = re.search(r"```\n(.*?)```", section.group(1), re.S) if section else None
    if block is None:
        return None
    return {line.split()[0].rstrip("/") for line in block.group(1).splitlines() if line.strip()}


def layout_gaps(files):
    named = readme_layout()
    if named is None:
        return ["README.md has no layout section (## Layout with a code block)"]
    # a folder is named by its own entry or by one of a folder inside it (crates/drives names crates)
    named |= {Path(name).parts[0] for name in named}
    folders = {Path(f).parts[0] for f in files if len(Path(f).parts) > 1}
    crates = {"/".join(Path(f).parts[:2]) for f in files if f.startswith("crates/") and len(Path(f).parts) > 2}
    return [f"README.md's layout does not name {name}/" for name in sorted((folders | crates) - named)]


def code_lines(lines, comment):
    """How many of `lines` hold code: neither blank nor only a comment starting with `comment`."""
    return sum(1 for line in lines if line.strip() and not line.strip().startswith(comment))


def long_python_functions(path):
    """`file:line name: N lines` of each function of the Python file at `path` over MAX_LINES."""
    lines = (ROOT / path).read_text().splitlines()
    return [
        f"{path}:{node.lineno} {node.name}: {length} lines of code (at most {MAX_LINES})"
        for node in ast.walk(ast.parse("\n".join(lines), filename=path))
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef)
        and (length := code_lines(lines[node.lineno - 1 : node.end_lineno], "#")) > MAX_LINES
    ]


def closing_brace(text, start):
    """The index of the brace that closes the one at `start` (braces in strings are rare enough in
    a macro's body to ignore)."""
    depth = 0
    for index in range(start, len(text)):
        depth += {"{": 1, "}": -1}.get(text[index], 0)
        if depth == 0:
            return index
    return len(text)


def long_macros(path):
    """`file:line name!: N lines` of each `macro_rules!` of the Rust file at `path` over MAX_LINES."""
    text = (ROOT / path).read_text()
    found = []
    for match in MACRO.finditer(text):
        body = text[match.end() - 1 : closing_brace(text, match.end() - 1) + 1]
        length = code_lines(body.splitlines(), "//")
        if length > MAX_LINES:
            line = text.count("\n", 0, match.start(1)) + 1
            found.append(f"{path}:{line} {match.group(1)}!: {length} lines of code (at most {MAX_LINES})")
    return found


def long_functions(files):
    python = [f for f in files if f.endswith(".py") and f.startswith(PYTHON_FOLDERS)]
    rust = [f for f in files if f.endswith(".rs") and "macro_rules!" in (ROOT / f).read_text()]
    return [problem for f in python for problem in long_python_functions(f)] + [
        problem for f in rust for problem in long_macros(f)
    ]


CRATE_PATH = re.compile(r"\bcrate::(\w+)")
ROOT_REEXPORT = re.compile(r"^pub use (\w+)::(?:\{([^}]*)\}|(\w+));", re.M)


def module_graph(src, files):
    """What each top-level module of the crate at `src` takes from the others by `crate::` paths."""
    root = (ROOT / src / "lib.rs").read_text() if (ROOT / src / "lib.rs").exists() else ""
    reexported = {}
    for match in ROOT_REEXPORT.finditer(root):
        for name in (match.group(2) or match.group(3)).split(","):
            reexported[name.strip()] = match.group(1)
    graph = {}
    for path in files:
        parts = Path(path).relative_to(src).parts
        if len(parts) == 1 and parts[0] in ("lib.rs", "main.rs"):
            continue
        module = Path(parts[0]).stem
        code = "\n".join(line.split("//")[0] for line in (ROOT / path).read_text().splitlines())
        for name in CRATE_PATH.findall(code):
            taken = reexported.get(name, name)
            if taken != module:
                graph.setdefault(module, set()).add(taken)
    return graph


def circles_in(graph):
    """The strongly connected sets of more than one module (Tarjan's algorithm)."""
    index, low, stack, found = {}, {}, [], []

    def visit(node):
        index[node] = low[node] = len(index)
        stack.append(node)
        for taken in graph.get(node, ()):
            if taken not in index:
                visit(taken)
                low[node] = min(low[node], low[taken])
            elif taken in stack:
                low[node] = min(low[node], index[taken])
        if low[node] == index[node]:
            circle = []
            while not circle or circle[-1] != node:
                circle.append(stack.pop())
            if len(circle) > 1:
                found.append(sorted(circle))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


def module_circles(files):
    sources = sorted({f[: f.index("/src/") + 4] for f in files if "/src/" in f and f.endswith(".rs")})
    sources += ["src"] if any(f.startswith("src/") and f.endswith(".rs") for f in files) else []
    problems = []
    for src in sources:
        rust = [f for f in files if f.startswith(src + "/") and f.endswith(".rs")]
        for circle in circles_in(module_graph(src, rust)):
            problems.append(f"{src}: the modules {', '.join(circle)} take from each other in a circle")
    return problems


def main():
    argparse.ArgumentParser(
        prog=sys.argv[0], description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    ).parse_args()
    files = git_files()
    problems = tracked_build_output(files) + long_functions(files) + dependencies_on_fmus() + layout_gaps(files)
    problems += module_circles(files)
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        sys.exit(1)
    print(
        "repository: no tracked build output, no dependency on an FMU crate, every folder in the README's layout, "
        f"no Python function or macro over {MAX_LINES} lines, no circle among a crate's modules"
    )


if __name__ == "__main__":
    main()
