"""Checks of the repository itself, run by scripts/test after scripts/build-fmus:

- no build output is tracked (a path through a `target/` folder at any depth, or `out/`);
- no workspace crate depends on an FMU crate, a cdylib that exports fmi2* functions (linking
  one into another crate would export its FMI functions from there too; fuzz/ is its own
  workspace and exempt): the crates share code through the library crates instead;
- the README's layout names every crate under crates/ and every top-level folder.

It prints the problems found and exits 1 if there are any.
"""

import argparse
import json
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BUILD_OUTPUT = ("target", "out")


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


def main():
    argparse.ArgumentParser(
        prog=sys.argv[0], description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    ).parse_args()
    files = git_files()
    problems = tracked_build_output(files) + dependencies_on_fmus() + layout_gaps(files)
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        sys.exit(1)
    print("repository: no tracked build output, no dependency on an FMU crate, every folder in the README's layout")


if __name__ == "__main__":
    main()
