#!/usr/bin/python3
"""Runs the readers' libFuzzer targets for a set time each and reports what they ran.

Builds them first in a clang tree of their own (POINTDETAIL_BUILD_FUZZERS, address and undefined
behaviour sanitizers; configured on first use), then runs each target from a working corpus that
starts as its seeds and regressions (seeds/<corpus>, regressions/<corpus>) and keeps what libFuzzer
finds between runs. A crashing input is reported, and with --keep-crashes copied into
regressions/<corpus>/, where ctest replays it (tests fuzz.replay.*) once the bug is fixed.

    Testing/Fuzz/run_fuzzers.py                      # every target, 10 minutes each
    Testing/Fuzz/run_fuzzers.py --seconds 60 --only ply --only vtp
    Testing/Fuzz/run_fuzzers.py --jobs 2             # two targets at a time

Like the benchmarks and the mutants, this is a job, not a test: it takes (targets x seconds).
Exit status: 0 when no target crashed, 1 when one did, 2 when the build failed.
"""
import argparse
import concurrent.futures
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))

# corpus folder -> target (as in CMakeLists.txt)
TARGETS = {
    "ply": "FuzzPlyFile",
    "obj": "FuzzObjFile",
    "off": "FuzzOffFile",
    "xyz": "FuzzXyzFile",
    "vtp": "FuzzVtpFile",
    "stage": "FuzzStageInputs",
    "pvtp": "FuzzParallelSummaryFile",
    "las": "FuzzLasFile",
    "e57": "FuzzE57File",
    "pcd": "FuzzPcdFile",
    "pts": "FuzzPtsFile",
    "ptx": "FuzzPtxFile",
    "csv": "FuzzCsvFile",
    "plybulk": "FuzzPlyBulkFile",
    "objbulk": "FuzzObjBulkFile",
    "offbulk": "FuzzOffBulkFile",
}


def build(build_dir, targets):
    if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
        os.makedirs(build_dir, exist_ok=True)
        environment = dict(os.environ, CC="clang", CXX="clang++")
        subprocess.run(["cmake", SOURCE, "-DCMAKE_BUILD_TYPE=RelWithDebInfo",
                        "-DPOINTDETAIL_BUILD_FUZZERS=ON", "-DPOINTDETAIL_BUILD_TESTING=OFF",
                        "-DPOINTDETAIL_BUILD_BENCHMARKS=OFF", "-DPOINTDETAIL_BUILD_APPLICATIONS=OFF",
                        "-DPython3_EXECUTABLE=/usr/bin/python3"],
                       cwd=build_dir, env=environment, check=True, stdout=subprocess.DEVNULL)
    jobs = str(os.cpu_count() or 2)
    subprocess.run(["cmake", "--build", build_dir, "--parallel", jobs, "--target"] + targets,
                   check=True, stdout=subprocess.DEVNULL)


def working_corpus(build_dir, corpus):
    """The target's corpus in the build tree: what earlier runs found, plus the seeds and
    regressions of the repository (copied again each run, in case they changed)."""
    folder = os.path.join(build_dir, "fuzz-corpus", corpus)
    os.makedirs(folder, exist_ok=True)
    for source in ("seeds", "regressions"):
        directory = os.path.join(HERE, source, corpus)
        if os.path.isdir(directory):
            for name in sorted(os.listdir(directory)):
                shutil.copyfile(os.path.join(directory, name), os.path.join(folder, source + "-" + name))
    return folder


def run_target(build_dir, corpus, seconds, leaks):
    program = os.path.join(build_dir, "bin", TARGETS[corpus])
    crashes = os.path.join(build_dir, "fuzz-crashes", corpus)
    os.makedirs(crashes, exist_ok=True)
    before = set(os.listdir(crashes))
    command = [program, working_corpus(build_dir, corpus),
               "-max_total_time=%d" % seconds, "-timeout=30", "-rss_limit_mb=2048",
               "-malloc_limit_mb=1024", "-print_final_stats=1", "-close_fd_mask=1",
               "-detect_leaks=%d" % int(leaks), "-artifact_prefix=" + crashes + "/"]
    started = time.monotonic()
    log_path = os.path.join(build_dir, "fuzz-%s.log" % corpus)
    with open(log_path, "w") as log:
        status = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT,
                                env=dict(os.environ, ASAN_OPTIONS="detect_leaks=%d" % int(leaks))).returncode
    with open(log_path, errors="replace") as log:
        text = log.read()
    executed = re.findall(r"stat::number_of_executed_units:\s*(\d+)", text)
    peak = re.findall(r"stat::peak_rss_mb:\s*(\d+)", text)
    found = sorted(set(os.listdir(crashes)) - before)
    return {
        "corpus": corpus, "target": TARGETS[corpus], "status": status,
        "seconds": time.monotonic() - started,
        "inputs": int(executed[-1]) if executed else None,
        "peak_mb": int(peak[-1]) if peak else None,
        "corpus_size": len(os.listdir(os.path.join(build_dir, "fuzz-corpus", corpus))),
        "crashes": [os.path.join(crashes, name) for name in found], "log": log_path,
    }


def keep(result):
    folder = os.path.join(HERE, "regressions", result["corpus"])
    os.makedirs(folder, exist_ok=True)
    for path in result["crashes"]:
        shutil.copyfile(path, os.path.join(folder, os.path.basename(path)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=int, default=600, help="time for each target (default 600)")
    parser.add_argument("--only", action="append", choices=sorted(TARGETS), help="run only this corpus (repeatable)")
    parser.add_argument("--jobs", type=int, default=1, help="targets run at a time (default 1)")
    parser.add_argument("--build-dir", default=os.path.join(SOURCE, "build-fuzz"), help="the clang tree (default build-fuzz/)")
    parser.add_argument("--keep-crashes", action="store_true", help="copy crashing inputs into regressions/")
    parser.add_argument("--leaks", action="store_true", help="also report memory leaks as failures")
    arguments = parser.parse_args()
    if arguments.seconds < 1 or arguments.jobs < 1:
        parser.error("--seconds and --jobs must be at least 1")
    corpora = arguments.only or list(TARGETS)
    build_dir = os.path.abspath(arguments.build_dir)
    try:
        build(build_dir, [TARGETS[c] for c in corpora])
    except subprocess.CalledProcessError as failure:
        print("run_fuzzers: the build failed (%s)" % failure, file=sys.stderr)
        return 2

    print("%-24s %8s %12s %10s %8s %8s  %s" % ("target", "seconds", "inputs run", "inputs/s", "corpus", "peak MB", "result"))
    crashed = False
    with concurrent.futures.ThreadPoolExecutor(arguments.jobs) as pool:
        futures = [pool.submit(run_target, build_dir, c, arguments.seconds, arguments.leaks) for c in corpora]
        for future in futures:
            r = future.result()
            rate = "%.0f" % (r["inputs"] / r["seconds"]) if r["inputs"] else "-"
            if r["crashes"] or r["status"] != 0:
                crashed = True
                verdict = "CRASH (exit %d): %s; log %s" % (r["status"], ", ".join(r["crashes"]) or "no input saved", r["log"])
                if arguments.keep_crashes:
                    keep(r)
            else:
                verdict = "no crash"
            print("%-24s %8.0f %12s %10s %8d %8s  %s" % (r["target"], r["seconds"], r["inputs"], rate,
                                                      r["corpus_size"], r["peak_mb"], verdict), flush=True)
    return 1 if crashed else 0


if __name__ == "__main__":
    sys.exit(main())
