#!/usr/bin/python3
"""The Python module's fc_triples against the exact engine alone, side by side (docs/benchmarks.md).

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--repeat R] [n ...]   (default n: 2000)

For each n: build/bench/bench_polygon writes bench_engine's polygon (V = 16, mu = 1/10); then, R
times alternating, the engine alone in C++ (WrenchTable + exact_fc_triples, a counting callback)
and exactgrasp.fc_triples(contacts) in this process (the same engine, filling the (K, 3) array).
Reading the file is outside both timings.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

import exactgrasp

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
tool = os.path.join(root, "build", "bench", "bench_polygon")

ap = argparse.ArgumentParser()
ap.add_argument("--repeat", type=int, default=3)
ap.add_argument("n", type=int, nargs="*", default=[2000])
args = ap.parse_args()

with tempfile.TemporaryDirectory() as tmp:
    for n in args.n:
        path = os.path.join(tmp, f"polygon-{n}.txt")
        subprocess.run([tool, "--write", str(n), path], check=True)
        contacts = exactgrasp.read(path)
        cpp, py = [], []
        for _ in range(args.repeat):
            out = subprocess.run([tool, "--time", path], check=True, capture_output=True, text=True).stdout.split()
            cpp.append(float(out[1]))
            k_cpp = int(out[2])
            t0 = time.perf_counter()
            triples = exactgrasp.fc_triples(contacts)
            py.append(time.perf_counter() - t0)
            k_py = len(triples)
            del triples
        same = "same K" if k_cpp == k_py else f"DIFFERENT K ({k_cpp} vs {k_py})"
        print(f"n={n} K={k_py} engine alone {' '.join(f'{t:.3f}' for t in cpp)} s, "
              f"fc_triples {' '.join(f'{t:.3f}' for t in py)} s, ratio of medians "
              f"{sorted(py)[len(py) // 2] / sorted(cpp)[len(cpp) // 2]:.3f}, {same}", flush=True)
sys.exit(0)
