#!/usr/bin/env python3
"""The house's function sizes: no function body in the tree over 150 lines, and none of a VTK
filter (Filters/vtk*.cxx: translation and error reporting only) over 120.

The sources are formatted by .clang-format (Allman braces), so a function's body opens with a
line holding only "{" at the indentation of its signature and closes with the first "}" there.
A body is a function's when the statement before it ends like a signature (a closing
parenthesis, possibly followed by const, override, noexcept or a trailing return type) and does
not start with a control keyword. clang-tidy's readability-function-size (.clang-tidy) checks
the same with the compiler's eyes; this needs nothing but Python, so it runs with the tests.

usage: check_function_size.py SOURCE_DIR [LIMIT FILTER_LIMIT]
"""
import os
import re
import subprocess
import sys

LIMIT = 150
FILTER_LIMIT = 120
CONTROL = re.compile(r"^(if|for|while|switch|catch|else|do|try|namespace|class|struct|enum|union|extern)\b")
SIGNATURE_END = re.compile(r"\)\s*(const)?\s*(override|final|noexcept)?\s*(->\s*[\w:<>, &*]+)?\s*$")


def sources(root):
    try:
        listed = subprocess.run(["git", "-C", root, "ls-files", "*.h", "*.cpp", "*.cxx"], capture_output=True,
                                text=True)
        if listed.returncode == 0 and listed.stdout.strip():
            return listed.stdout.split()
    except OSError:
        pass  # no git
    found = []  # (not a git checkout: walk the tree)
    for folder, _, files in os.walk(root):
        if "/build" in folder or "/." in folder:
            continue
        found += [os.path.relpath(os.path.join(folder, f), root) for f in files if f.endswith((".h", ".cpp", ".cxx"))]
    return found


def functions(lines):
    """(first line number, number of lines, signature) of every function body."""
    for i, line in enumerate(lines):
        if line.strip() != "{" or i == 0:
            continue
        indent = len(line) - len(line.lstrip())
        start = i - 1  # the statement before: back over its continuation lines
        while start > 0 and lines[start].strip() and len(lines[start]) - len(lines[start].lstrip()) > indent:
            start -= 1
        statement = " ".join(l.strip() for l in lines[start:i])
        if not statement or CONTROL.match(statement) or statement.startswith(("}", "#", "//")):
            continue
        if not SIGNATURE_END.search(lines[i - 1].split("//")[0].rstrip()) and ") :" not in statement and \
                not lines[i - 1].lstrip().startswith((":", ",")):
            continue
        end = i + 1
        while end < len(lines) and not (lines[end].startswith(" " * indent + "}") and
                                         len(lines[end]) - len(lines[end].lstrip()) == indent):
            end += 1
        yield start + 1, end - i + 1, statement[:90]


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    limits = (int(sys.argv[2]), int(sys.argv[3])) if len(sys.argv) > 3 else (LIMIT, FILTER_LIMIT)
    over = []
    for path in sources(root):
        with open(os.path.join(root, path), errors="replace") as f:
            lines = f.read().split("\n")
        limit = limits[1] if re.match(r"Filters/vtk\w+\.cxx$", path) else limits[0]
        for first, size, signature in functions(lines):
            if size > limit:
                over.append(f"{path}:{first}: {size} lines (at most {limit}): {signature}")
    for line in over:
        print(line)
    print(f"{len(over)} functions over their size" if over else "every function within its size")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
