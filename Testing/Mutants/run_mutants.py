#!/usr/bin/env python3
"""Puts each mutant of mutants.py into a copy of the tree, rebuilds the core and filter test
programs and runs their tests: a mutant is caught when a test fails. A benchmark-like job, not
part of ctest (an hour on two cores).

usage: Testing/Mutants/run_mutants.py [--work DIR] [--only NAME ...] [--jobs N]

A mutant may name its own build targets and tests (the readers' guard the fuzz replays, the
editor's its widget test); by default the core and filter test programs and their tests.

The copy and its build stay in DIR (default: /var/tmp/pointdetail-mutants), so a second run
rebuilds only what a mutant touches. The report (also DIR/report.txt) lists, per mutant, the
tests that caught it; the exit status is 1 when one went through."""

import argparse
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mutants import MUTANTS  # noqa: E402

SOURCE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
TARGETS = ["PointDetailCoreTests", "PointDetailFilterTests"]
TESTS = r"^(core|filters)\."


def copy_tree(destination):
    """the checkout's files (committed or not, as git lists them) into `destination`"""
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=SOURCE, check=True,
                           capture_output=True, text=True).stdout.split()
    for name in files:
        source = os.path.join(SOURCE, name)
        target = os.path.join(destination, name)
        if not os.path.isfile(source):
            continue
        os.makedirs(os.path.dirname(target), exist_ok=True)
        if not os.path.exists(target) or open(source, "rb").read() != open(target, "rb").read():
            shutil.copy2(source, target)


def build(build_dir, jobs, targets=TARGETS):
    result = subprocess.run(["cmake", "--build", build_dir, "-j", str(jobs), "--target", *targets],
                            capture_output=True, text=True)
    return result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]


def failing_tests(build_dir, jobs, tests=TESTS):
    result = subprocess.run(["ctest", "-j", str(jobs), "-R", tests, "--timeout", "600"], cwd=build_dir,
                            capture_output=True, text=True)
    failed = re.findall(r"^\s*\d+ - (\S+) \(", result.stdout, re.M)
    ran = re.search(r"tests passed, (\d+) tests failed out of (\d+)", result.stdout)
    return failed, int(ran.group(2)) if ran else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--work", default="/var/tmp/pointdetail-mutants")
    parser.add_argument("--only", nargs="*")
    parser.add_argument("--jobs", type=int, default=2)
    options = parser.parse_args()
    tree = os.path.join(options.work, "source")
    build_dir = os.path.join(options.work, "build")
    copy_tree(tree)
    if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
        subprocess.run(["cmake", "-S", tree, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                        "-DPOINTDETAIL_BUILD_BENCHMARKS=OFF",
                        "-DPOINTDETAIL_SHARED_DATA_DIR=" + os.path.join(SOURCE, "..", "shared", "data")],
                       check=True, capture_output=True)
    else:  # (the copy may have new files and targets)
        subprocess.run(["cmake", build_dir], check=True, capture_output=True)
    chosen = [m for m in MUTANTS if not options.only or m["name"] in options.only]
    targets = sorted({t for m in chosen for t in m.get("targets", TARGETS)})
    tests = "|".join(sorted({m.get("tests", TESTS) for m in chosen}))
    ok, log = build(build_dir, options.jobs, targets)
    if not ok:
        sys.exit("the unmutated tree does not build:\n" + log)
    failed, count = failing_tests(build_dir, options.jobs, tests)
    if failed or count == 0:
        sys.exit("the unmutated tree does not pass its tests: %s" % failed)
    print("unmutated: %d tests pass" % count, flush=True)

    lines = []
    escaped = 0
    for mutant in chosen:
        path = os.path.join(tree, mutant["file"])
        original = open(path).read()
        if original.count(mutant["old"]) != 1:
            sys.exit("%s: its text is not found once in %s: update mutants.py" % (mutant["name"], mutant["file"]))
        start = time.time()
        try:
            with open(path, "w") as out:
                out.write(original.replace(mutant["old"], mutant["new"]))
            ok, _ = build(build_dir, options.jobs, mutant.get("targets", TARGETS))
            failed = (failing_tests(build_dir, options.jobs, mutant.get("tests", TESTS))[0] if ok
                      else ["(does not build)"])
        finally:
            with open(path, "w") as out:
                out.write(original)
        escaped += not failed
        verdict = ("caught by " + ", ".join(failed[:4]) + (" and %d more" % (len(failed) - 4) if len(failed) > 4 else "")
                   if failed else "NOT CAUGHT")
        line = "%-28s %-8s %s  (%s)" % (mutant["name"], "%.0f s" % (time.time() - start), verdict, mutant["why"])
        print(line, flush=True)
        lines.append(line)
    build(build_dir, options.jobs, targets)  # (the copy's build back to the unmutated tree)
    summary = "%d of %d mutants caught" % (len(lines) - escaped, len(lines))
    print(summary)
    with open(os.path.join(options.work, "report.txt"), "w") as report:
        report.write("\n".join(lines + [summary]) + "\n")
    sys.exit(1 if escaped else 0)


if __name__ == "__main__":
    main()
