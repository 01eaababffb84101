#!/usr/bin/env python3
"""Checks every #include of the project's parts against the layer map.

The map is the table between the layer-map markers of docs/architecture.md. A part may
include its own headers, the headers of the parts in its "may use" cell, the standard
library, and the libraries of its "libraries" cell (Qt, Eigen, nlohmann). Anything else
is reported as FILE:LINE: message, and the exit status is 1. `--root DIR` checks another
tree (the tests give it one that breaks the map).
"""

import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
if len(sys.argv) == 3 and sys.argv[1] == "--root":
    ROOT = pathlib.Path(sys.argv[2]).resolve()
elif len(sys.argv) != 1:
    sys.exit("usage: check-layers.py [--root DIR]")
MAP = ROOT / "docs" / "architecture.md"
SOURCE_SUFFIXES = {".h", ".cpp", ".in"}
# The first component of an angle include, for each library the map can name.
LIBRARY_OF = {"Eigen": "Eigen", "nlohmann": "nlohmann"}
QUOTED = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
ANGLED = re.compile(r"^\s*#\s*include\s*<([^>]+)>")


class Part:
    def __init__(self, name, folder, prefix, uses, libraries):
        self.name = name
        self.folder = folder
        self.prefix = prefix
        self.uses = uses
        self.libraries = libraries


def cell_list(cell):
    return [item.strip() for item in cell.split(",") if item.strip()]


def read_map():
    text = MAP.read_text(encoding="utf-8")
    inside = False
    parts = []
    for number, line in enumerate(text.splitlines(), 1):
        if line.startswith("<!-- layer-map"):
            inside = True
            continue
        if line.startswith("<!-- /layer-map"):
            break
        if not inside or not line.startswith("|") or line.startswith("| part") or "---" in line:
            continue
        cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
        if len(cells) < 5:
            sys.exit(f"{MAP}:{number}: a layer-map row needs 5 cells or more")
        name, folder, prefix, uses, libraries = cells[:5]
        parts.append(Part(name, folder.strip("`"), prefix.strip("`"), cell_list(uses),
                          cell_list(libraries)))
    if not parts:
        sys.exit(f"{MAP}: no layer map found")
    known = {part.name for part in parts}
    for part in parts:
        for used in part.uses:
            if used not in known:
                sys.exit(f"{MAP}: part '{part.name}' uses an unknown part '{used}'")
    return parts


def part_of_include(parts, path):
    """The part whose include prefix is the longest start of path, or None."""
    best = None
    for part in parts:
        if path.startswith(part.prefix) and (best is None or len(part.prefix) > len(best.prefix)):
            best = part
    return best


def check_file(parts, part, file):
    problems = []
    for number, line in enumerate(file.read_text(encoding="utf-8").splitlines(), 1):
        where = f"{file.relative_to(ROOT)}:{number}"
        quoted = QUOTED.match(line)
        if quoted:
            path = quoted.group(1)
            if "/" not in path:
                continue  # a header beside the file, inside its own part
            target = part_of_include(parts, path)
            if target is None:
                problems.append(f"{where}: '{path}' is a header of no part in the layer map")
            elif target is not part and target.name not in part.uses:
                problems.append(f"{where}: part '{part.name}' may not include '{path}' "
                                f"(part '{target.name}'): see docs/architecture.md")
            continue
        angled = ANGLED.match(line)
        if angled:
            first = angled.group(1).split("/")[0]
            library = "Qt" if first.startswith("Q") else LIBRARY_OF.get(first)
            if library is not None and library not in part.libraries:
                problems.append(f"{where}: part '{part.name}' may not use {library} "
                                f"('<{angled.group(1)}>'): see docs/architecture.md")
    return problems


def main():
    parts = read_map()
    problems = []
    for part in parts:
        folder = ROOT / part.folder
        if not folder.is_dir():
            problems.append(f"{MAP.relative_to(ROOT)}: part '{part.name}': no folder {part.folder}")
            continue
        for file in sorted(folder.rglob("*")):
            if file.suffix in SOURCE_SUFFIXES and file.is_file():
                problems.extend(check_file(parts, part, file))
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print(f"check-layers: {len(problems)} include(s) break the layer map", file=sys.stderr)
        return 1
    print(f"check-layers: {len(parts)} parts, every include follows the layer map")
    return 0


if __name__ == "__main__":
    sys.exit(main())
