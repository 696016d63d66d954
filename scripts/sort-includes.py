#!/usr/bin/env python3
"""Sorts the project includes of every .hpp/.cpp (docs/conventions.md, "Formatting").

Each run of consecutive `#include "..."` lines is sorted by path; `#include <...>`
lines, blank lines and anything else end a run and stay where they are. In a .cpp
the file's own header (its path with .hpp) stays first.

    scripts/sort-includes.py [ROOT]           rewrite the unsorted files
    scripts/sort-includes.py --check [ROOT]   list them and exit 1 (ctest `sort-includes`)
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SKIP_DIRS = {".git", "corpus"}  # tests/fuzz/corpus holds inputs, not sources


def sorted_lines(rel_path, lines):
    # Includes are written from the project root: contact/interface.cpp includes "contact/interface.hpp".
    own = os.path.splitext(rel_path)[0] + ".hpp" if rel_path.endswith(".cpp") else None
    out, run = [], []

    def flush():
        head = [l for l in run if INCLUDE.match(l).group(1) == own][:1]
        rest = list(run)
        for l in head:
            rest.remove(l)
        out.extend(head + sorted(rest, key=lambda l: INCLUDE.match(l).group(1)))
        run.clear()

    for line in lines:
        if INCLUDE.match(line):
            run.append(line)
        else:
            flush()
            out.append(line)
    flush()
    return out


def source_files(root):
    for folder, dirs, files in os.walk(root):
        # Build trees (anything with a CMakeCache.txt, or named build*) are not sources.
        dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS and not d.startswith("build")
                         and not os.path.exists(os.path.join(folder, d, "CMakeCache.txt")))
        for name in sorted(files):
            if name.endswith((".hpp", ".cpp")):
                yield os.path.join(folder, name)


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    if len(args) > 1 or any(a.startswith("-") for a in args):
        sys.exit(__doc__)
    root = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    unsorted = []
    for path in source_files(root):
        with open(path, encoding="utf-8") as f:
            lines = f.readlines()
        rel = os.path.relpath(path, root).replace(os.sep, "/")
        new = sorted_lines(rel, lines)
        if new != lines:
            unsorted.append(rel)
            if not check:
                with open(path, "w", encoding="utf-8") as f:
                    f.writelines(new)
    for p in unsorted:
        print(("unsorted includes: " if check else "sorted: ") + p)
    return 1 if check and unsorted else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
