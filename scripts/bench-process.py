#!/usr/bin/env python3
"""Whole-process times of abut (issue 16: "a lean process"): start-up, and a run of
the two-oscillator scene at the cheapest setting that holds 0.1 % (Newmark, event
location, dt = 5 s / 5500; docs/benchmarks.md (e)), with and without history.csv.

Prints, per command, the minimum and the median wall time over N runs (the minimum is
the figure to compare: the VM's speed drifts) and, when valgrind is installed, the
instruction count of one run (independent of the machine's load).

    python3 scripts/bench-process.py [BUILD_DIR] [--runs N]
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

build = "build"
runs = 30
args = sys.argv[1:]
while args:
    a = args.pop(0)
    if a == "--runs":
        runs = int(args.pop(0))
    else:
        build = a
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
abut = os.path.join(build, "bin", "abut")
if not os.path.exists(abut):
    sys.exit(f"bench-process: {abut} not found (build first: make build)")
osc = os.path.join(root, "scenes", "two-oscillators.json")
paper = os.path.join(root, "scenes", "liolios-two-buildings.json")
out = tempfile.mkdtemp(prefix="abut-bench-process-")
robust = ["--integrator", "newmark", "--dt", repr(5.0 / 5500), "--step-control", "locate", "--no-plots",
          "--no-progress"]
# The peaks interpolated between the samples (the default since 2026-12-20):
# `abut_bench --only=osc` (e) finds these the cheapest robust settings.
located = ["--integrator", "newmark", "--dt", "0.002", "--step-control", "locate", "--no-plots", "--no-progress"]
adaptive = ["--integrator", "newmark", "--dt", "0.005", "--adaptive", "0.08", "--no-plots", "--no-progress"]
commands = [
    ("abut --help", [abut, "--help"]),
    ("two oscillators, robust 0.1 % with sampled peaks (newmark, located, 5500 steps), no history",
     [abut, "run", osc, "--out", out + "/a", "--no-history"] + robust),
    ("two oscillators, robust 0.1 % (newmark, located, 2500 steps), no history",
     [abut, "run", osc, "--out", out + "/d", "--no-history"] + located),
    ("two oscillators, robust 0.1 % (newmark, adaptive, tolerance 0.08), no history",
     [abut, "run", osc, "--out", out + "/e", "--no-history"] + adaptive),
    ("two oscillators, scene as shipped (houbolt, 0.5 ms, history)",
     [abut, "run", osc, "--out", out + "/b", "--no-plots", "--no-progress"]),
    ("paper scene C-H-0 as shipped (history)", [abut, "run", paper, "--out", out + "/c", "--no-plots", "--no-progress"]),
]


def wall(cmd):
    t0 = time.perf_counter()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.perf_counter() - t0


def instructions(cmd):
    if shutil.which("valgrind") is None:
        return None
    r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"] + cmd,
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, check=True)
    for line in r.stderr.splitlines():
        if "refs:" in line:
            return int(line.split()[-1].replace(",", ""))
    return None


true_min = min(wall(["/bin/true"]) for _ in range(runs))
print(f"whole-process wall time, {runs} runs ({os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}); "
      f"/bin/true: {1e3 * true_min:.2f} ms")
print(f"{'command':<62}{'min [ms]':>10}{'median':>10}{'instructions':>15}")
for name, cmd in commands:
    times = sorted(wall(cmd) for _ in range(runs))
    n = instructions(cmd)
    print(f"{name:<62}{1e3 * times[0]:>10.2f}{1e3 * times[len(times) // 2]:>10.2f}"
          f"{'' if n is None else f'{n / 1e6:.1f} M':>15}")
shutil.rmtree(out)
