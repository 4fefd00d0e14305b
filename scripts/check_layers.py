#!/usr/bin/env python3
"""Checks the include graph against the layer order (docs/extending.md, "Layers"):

    support -> model -> collision -> problem -> config -> forms, optimizers -> bench -> apps, python

A file may include files of its own layer and of the layers before it, never of a later one; forms
and optimizers are one layer (the back ends use forms, the forms use the Objective). Also: a public
header (include/sextic/) includes no private one (src/), no two files include each other, directly
or around a loop, and yaml-cpp, CLI11 and pybind11 are used only where they belong (the readers,
the bench's suite files, the tool, the Python module). Prints every violation with its file and line; exit 1 when there is one.

    scripts/check_layers.py [REPOSITORY]
"""
import re
import sys
from pathlib import Path

RANK = {
    "support": 0,
    "model": 1,
    "collision": 2,
    "problem": 3,
    "config": 4,
    "forms": 5,
    "optimizers": 5,
    "bench": 6,
    "backends": 6,  # include/sextic/backends.hpp, src/backends.cpp: registers the back ends
    "apps": 7,
    "python": 7,
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SYSTEM = re.compile(r'^\s*#\s*include\s+<([^>]+)>')
# Libraries that only some layers may use: the readers own the file formats, the tool its command line.
ONLY_IN = {"yaml-cpp/": {"config", "bench", "apps", "python"}, "CLI/": {"apps"}, "pybind11/": {"python"}}


def layer_of(path: Path, root: Path):
    """The layer of a file of the repository, or None for files outside the layered code."""
    rel = path.relative_to(root).parts
    if rel[0] == "include" and len(rel) >= 3 and rel[1] == "sextic":
        return "backends" if rel[2] == "backends.hpp" else rel[2]
    if rel[0] == "src":
        return "backends" if rel[1] == "backends.cpp" else rel[1]
    if rel[0] == "apps":
        return "apps"
    if rel[0] == "python" and len(rel) > 1 and rel[1] == "src":
        return "python"
    return None


def resolve(name: str, including: Path, root: Path):
    """The file an #include "name" refers to, by the include paths the build gives: the including
    file's folder, include/, src/, apps/sextic (for the Python module)."""
    for base in (including.parent, root / "include", root / "src", root / "apps" / "sextic"):
        candidate = (base / name).resolve()
        if candidate.is_file() and root in candidate.parents:
            return candidate
    return None  # generated (paper_config.hpp, build_info.hpp) or a system header


def main() -> int:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent).resolve()
    files = [p for folder in ("include", "src", "apps", "python/src") for p in (root / folder).rglob("*")
             if p.suffix in {".hpp", ".cpp", ".h"} and layer_of(p, root)]
    unknown = sorted({layer_of(p, root) for p in files} - set(RANK))
    problems = [f"unknown layer folder(s): {', '.join(unknown)} (add them to RANK in {Path(__file__).name})"] if unknown else []
    graph = {}
    for path in files:
        source_layer = layer_of(path, root)
        edges = graph.setdefault(path, [])
        for number, line in enumerate(path.read_text().splitlines(), 1):
            system = SYSTEM.match(line)
            if system:
                for prefix, layers in ONLY_IN.items():
                    if system.group(1).startswith(prefix) and source_layer not in layers:
                        problems.append(f"{path.relative_to(root)}:{number}: {source_layer} includes <{system.group(1)}>, "
                                        f"which only {', '.join(sorted(layers))} may use")
            m = INCLUDE.match(line)
            if not m:
                continue
            target = resolve(m.group(1), path, root)
            if target is None:
                continue
            edges.append((target, number))
            target_layer = layer_of(target, root)
            where = f"{path.relative_to(root)}:{number}"
            if target_layer is None:
                problems.append(f"{where}: includes {m.group(1)}, which is outside the layered code")
            elif RANK.get(target_layer, 99) > RANK.get(source_layer, 99):
                problems.append(f"{where}: {source_layer} includes {target.relative_to(root)} ({target_layer}), a later layer")
            if path.parts[len(root.parts)] == "include" and target.parts[len(root.parts)] != "include":
                problems.append(f"{where}: a public header includes the private {target.relative_to(root)}")
    # Loops: depth-first search for a back edge.
    state = {}

    def visit(node, stack):
        state[node] = 1
        stack.append(node)
        for target, number in graph.get(node, []):
            if state.get(target) == 1:
                loop = stack[stack.index(target):] + [target]
                problems.append("include loop: " + " -> ".join(str(p.relative_to(root)) for p in loop))
            elif target not in state:
                visit(target, stack)
        stack.pop()
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node, [])
    for p in problems:
        print(p)
    print(f"check_layers: {len(files)} files, {sum(len(e) for e in graph.values())} includes, "
          f"{len(problems)} problem{'s' if len(problems) != 1 else ''}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
