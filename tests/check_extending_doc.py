#!/usr/bin/env python3
"""Checks docs/extending.md against the code, so its recipes stay true:

- every file it names in backquotes exists (paths under include/ may be written from sextic/);
- every "`path` (N lines" gives that file's line count;
- "N visits in M files": the obstacle-shape visits (std::visit over an Obstacle, one lambda per
  shape) in the files the recipe lists number N, in M files.

    tests/check_extending_doc.py [REPOSITORY]
"""
import re
import sys
from pathlib import Path

root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent)
doc = (root / "docs/extending.md").read_text()
problems = []


def resolve(name):
    for candidate in (root / name, root / "include" / name):
        if candidate.exists():
            return candidate
    return None


for name in sorted(set(re.findall(r"`([A-Za-z0-9_./-]+\.(?:cpp|hpp|js|sh|py|md|yaml|cmake))`", doc))):
    if resolve(name) is None:
        problems.append(f"names '{name}', which does not exist")

for name, count in re.findall(r"`([A-Za-z0-9_./-]+)` \((\d+) lines", doc):
    path = resolve(name)
    if path is None:
        continue  # reported above
    lines = len(path.read_text().splitlines())
    if lines != int(count):
        problems.append(f"says '{name}' has {count} lines; it has {lines}")

# The obstacle-shape recipe: "N visits in M files (`a.cpp`: ...; `b.cpp`: ...)".
section = doc[doc.index("## An obstacle shape"):]
section = section[: section.index("\n## ", 3)]
m = re.search(r"(\d+) visits\s+in (\d+) files", section)
if not m:
    problems.append("the obstacle-shape recipe no longer says how many visits in how many files")
else:
    listed = re.findall(r"`((?:src|apps)/[A-Za-z0-9_./-]+\.cpp)`:", section)
    visits, files = 0, 0
    for name in listed:
        text = (root / name).read_text().splitlines()
        here = 0
        for i, line in enumerate(text):
            if "std::visit(" in line and any(
                re.search(r"\((const )?(Box|Sphere|Cylinder)&", later) for later in text[i : i + 4]
            ):
                here += 1
        visits += here
        files += 1 if here else 0
    if (visits, files) != (int(m.group(1)), int(m.group(2))):
        problems.append(
            f"says {m.group(1)} visits in {m.group(2)} files; the listed files have {visits} in {files}"
        )
    # Every file of src/ or apps/ that visits shapes must be listed.
    for path in sorted(list((root / "src").rglob("*.cpp")) + list((root / "apps").rglob("*.cpp"))):
        rel = path.relative_to(root).as_posix()
        text = path.read_text().splitlines()
        if rel not in listed and any(
            "std::visit(" in line and any(re.search(r"\((const )?(Box|Sphere|Cylinder)&", l) for l in text[i : i + 4])
            for i, line in enumerate(text)
        ):
            problems.append(f"the obstacle-shape recipe does not list {rel}, which visits the shapes")

for p in problems:
    print(f"docs/extending.md: {p}")
print(f"check_extending_doc: {len(problems)} problems")
sys.exit(1 if problems else 0)
