#!/usr/bin/env python3
"""Python binding overhead: grasps per second for L1 epsilon with 4 soft contacts, evaluated from
Python (softgrasp module) and from C++ (bench_python_overhead) on the same grasps.

    /usr/bin/python3 bench/python_bench.py [BUILD_DIR]   (default build/release; needs the
    targets _softgrasp and bench_python_overhead built there)

Per grasp both do the same work: 4 Contact.soft_finger from (3,) arrays → Grasp → contact wrench
sets (4 × 40) → GraspWrenchSpace(L1) → compute_epsilon (exact); Python builds the space with
GraspWrenchSpace(grasp, type), which keeps the wrench sets in C++. The sums of epsilon must agree
exactly (same inputs, same C++ code). Also timed: the same loop on a 2-thread pool (the GIL is
released in compute_epsilon), and softgrasp.quality(dict) (the CLI's full report: both spaces,
bounds, volumes; much more work per grasp).
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

ROOT = pathlib.Path(__file__).resolve().parents[1]
BUILD = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "build" / "release").resolve()
sys.path.insert(0, str(BUILD / "python"))

import numpy as np  # noqa: E402

import softgrasp as sg  # noqa: E402

GRASPS, MU, E_Z = 256, 0.8, 0.004


def random_grasps(seed=1234):
    """Contacts on an ellipsoid with inward normals (as tests/testing/random_grasp.hpp)."""
    rng = np.random.default_rng(seed)
    axes = np.array([0.03, 0.02, 0.025])
    grasps = []
    for _ in range(GRASPS):
        d = rng.normal(size=(4, 3))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        p = axes * d
        n = -p / axes**2
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        grasps.append((p, n))
    return grasps


def epsilon_l1(grasp):
    p, n = grasp
    contacts = [sg.Contact.soft_finger(p[i], n[i], MU, E_Z) for i in range(4)]
    g = sg.Grasp(contacts)
    gws = sg.GraspWrenchSpace(g, sg.GwsType.kL1)  # wrench sets built in C++
    return sg.compute_epsilon(gws).epsilon


def best_rate(run, repeats=5):
    """Grasps per second of the fastest of `repeats` runs, and run's result."""
    best, result = float("inf"), None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = run()
        best = min(best, time.perf_counter() - t0)
    return GRASPS / best, result


def main():
    grasps = random_grasps()
    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / "grasps.txt"
        with open(path, "w") as f:
            for p, n in grasps:
                for i in range(4):
                    f.write(" ".join(repr(float(v)) for v in (*p[i], *n[i], MU, E_Z)) + "\n")
        out = subprocess.run(
            [str(BUILD / "bench" / "bench_python_overhead"), "--benchmark_format=json",
             "--benchmark_min_time=1"], env=dict(os.environ, SOFTGRASP_BENCH_GRASPS=str(path)),
            capture_output=True, text=True, check=True).stdout
    cpp = json.loads(out)["benchmarks"][0]
    cpp_rate, cpp_sum = cpp["items_per_second"], cpp["eps_sum"]

    py_rate, eps = best_rate(lambda: [epsilon_l1(g) for g in grasps])
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded_rate, eps_threaded = best_rate(lambda: list(pool.map(epsilon_l1, grasps)))
    specs = [{"contacts": [{"position": p[i].tolist(), "normal": n[i].tolist(), "mu": MU,
                            "model": "sfc", "e_z": E_Z} for i in range(4)]} for p, n in grasps]
    quality_rate, reports = best_rate(lambda: [sg.quality(s) for s in specs], repeats=1)

    assert eps == eps_threaded
    assert [r["epsilon_l1"] for r in reports] == eps
    same = "identical" if sum(eps) == cpp_sum else f"DIFFER: {sum(eps)!r} vs {cpp_sum!r}"
    print(f"{GRASPS} grasps, 4 soft contacts x 40 points, L1 epsilon (exact); "
          f"sum of epsilon Python vs C++: {same}")
    print("| evaluation | grasps/s | vs C++ |")
    print("|---|---:|---:|")
    print(f"| C++ loop (bench_python_overhead) | {cpp_rate:,.0f} | 1.00 |")
    print(f"| Python loop, 1 thread | {py_rate:,.0f} | {py_rate / cpp_rate:.2f} |")
    print(f"| Python loop, ThreadPoolExecutor(2) | {threaded_rate:,.0f} | "
          f"{threaded_rate / cpp_rate:.2f} |")
    print(f"| softgrasp.quality(dict), full CLI report | {quality_rate:,.0f} | "
          f"{quality_rate / cpp_rate:.2f} |")


if __name__ == "__main__":
    main()
