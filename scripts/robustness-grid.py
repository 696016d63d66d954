#!/usr/bin/env python3
"""Runs `abut run` over the robustness perturbation grid and counts failures.

Grid (the one tests/lib/scene/robustness_matrix_test.cpp runs in C++): scene x step
control x integrator x dt x gap x friction f x fracture memory x record x solver.
The scene files are perturbed as JSON (gap, f, fracture_memory, ground motion,
lcp_solver), the rest through the command line.

usage: scripts/robustness-grid.py ABUT_EXE [--solvers lemke,murty] [--duration 5] [--jobs 2] [--scenes ...]
Prints one line per failing run and a summary: runs, failures, fallback uses.
"""
import argparse, itertools, json, os, subprocess, sys, tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared")

def variants(scene_path, args):
    doc = json.load(open(scene_path))
    frictional = any("tangential_law" in p for i in doc.get("interfaces", []) for p in i["pairs"])
    fs = [0.0, 0.4, 1.0] if frictional else [None]
    # Fracture memory is an option of the piecewise-linear (crushing) law only.
    softening = any(p["normal_law"]["type"] == "piecewise_linear" for i in doc.get("interfaces", []) for p in i["pairs"])
    fms = [False, True] if softening else [False]
    records = ["pulse", "elcentro"]
    for sc, integ, dt, gap, f, fm, rec, solver in itertools.product(
            ["accept", "locate"], ["houbolt", "newmark", "generalized-alpha"], [0.002, 0.001, 0.0005, 0.0002, 0.0001],
            [0.0, 0.002, 0.005], fs, fms, records, args.solvers.split(",")):
        d = json.loads(json.dumps(doc))
        for i in d["interfaces"]:
            for p in i["pairs"]:
                p["gap"] = gap
                if f is not None:
                    p["tangential_law"]["f"] = f
                if p["normal_law"]["type"] == "piecewise_linear":
                    p["normal_law"]["fracture_memory"] = fm
        if rec == "elcentro":
            d["ground_motions"] = [{"type": "at2", "file": os.path.join(SHARED, "ground-motions", "elCentro.AT2"),
                                    "scale": 0.5, "direction": "x"}]
        d["analysis"]["lcp_solver"] = solver
        d["output"] = {"history": False}
        name = f"{os.path.basename(scene_path)} {sc} {integ} dt={dt} gap={gap} f={f} fm={fm} {rec} {solver}"
        yield name, d, ["--step-control", sc, "--integrator", integ, "--dt", str(dt), "--duration", str(args.duration)]

def run(exe, name, doc, extra, tmp):
    fd, path = tempfile.mkstemp(suffix=".json", dir=tmp)
    with os.fdopen(fd, "w") as fh:
        json.dump(doc, fh)
    out = path[:-5] + "-out"
    p = subprocess.run([exe, "run", path, "--out", out, "--no-progress", "--no-plots"] + extra, capture_output=True, text=True)
    fallback = None
    if p.returncode == 0:
        try:
            st = json.load(open(os.path.join(out, "summary.json")))["statistics"]
            fallback = st.get("lcp_fallback")
        except (OSError, ValueError):
            pass
    return name, p.returncode, (p.stderr.strip().splitlines() or [""])[-1], fallback

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("exe")
    ap.add_argument("--solvers", default="lemke")
    ap.add_argument("--duration", type=float, default=5.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--scenes", nargs="*", default=[os.path.join(ROOT, "scenes", s) for s in sorted(os.listdir(os.path.join(ROOT, "scenes"))) if s.endswith(".json")])
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        jobs = [v for s in args.scenes for v in variants(s, args)]
        failures, rescued, splits = 0, 0, 0
        with ThreadPoolExecutor(args.jobs) as ex:
            for name, rc, err, fb in ex.map(lambda v: run(args.exe, v[0], v[1], v[2], tmp), jobs):
                if rc != 0:
                    failures += 1
                    print(f"FAIL {name}: {err}")
                elif fb:
                    rescued += fb["rescued"]
                    splits += fb["step_splits"]
                    if fb["rescued"] or fb["step_splits"]:
                        print(f"rescued {name}: {fb}")
        print(f"runs {len(jobs)}, failures {failures}, LCPs rescued {rescued}, step splits {splits}")
        return 1 if failures else 0

if __name__ == "__main__":
    sys.exit(main())
