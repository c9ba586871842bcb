#!/usr/bin/python3
"""The Python module's fc_triples against the exact engine alone, side by side (docs/benchmarks.md).

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--repeat R] [n ...]   (default n: 2000)

For each n: build/bench/bench_polygon writes bench_engine's polygon (V = 16, mu = 1/10); then, R
times alternating, the engine alone in C++ (WrenchTable + exact_fc_triples, a counting callback)
and exactgrasp.fc_triples(contacts) in this process (the same engine, filling the (K, 3) array).
Reading the file is outside both timings. For scale, each round also times numpy writing a
fresh (K, 3) int32 array once: the cost of the output's memory alone. Wall-clock seconds and CPU seconds (user + system, from
getrusage: the C++ child's, this process's) are both printed: on a loaded machine the CPU times are
the steadier comparison.
"""
import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

import exactgrasp

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
tool = os.path.join(root, "build", "bench", "bench_polygon")

ap = argparse.ArgumentParser()
ap.add_argument("--repeat", type=int, default=3)
ap.add_argument("n", type=int, nargs="*", default=[2000])
args = ap.parse_args()



def cpu(who):
    r = resource.getrusage(who)
    return r.ru_utime + r.ru_stime


def fmt(ts):
    return " ".join(f"{t:.3f}" for t in ts)


def ratio(a, b):
    return sorted(a)[len(a) // 2] / sorted(b)[len(b) // 2]


with tempfile.TemporaryDirectory() as tmp:
    for n in args.n:
        path = os.path.join(tmp, f"polygon-{n}.txt")
        subprocess.run([tool, "--write", str(n), path], check=True)
        contacts = exactgrasp.read(path)
        cpp, py, cpp_cpu, py_cpu, fill, fill_cpu = [], [], [], [], [], []
        for _ in range(args.repeat):
            c0 = cpu(resource.RUSAGE_CHILDREN)
            out = subprocess.run([tool, "--time", path], check=True, capture_output=True, text=True).stdout.split()
            cpp_cpu.append(cpu(resource.RUSAGE_CHILDREN) - c0)  # includes reading the file (milliseconds)
            cpp.append(float(out[1]))
            k_cpp = int(out[2])
            # The floor of any (K, 3) int32 output: fresh memory written once, as cold as fc_triples'
            # own (the pauses let the kernel take freed pages back first, as between the runs).
            time.sleep(3)
            c0 = cpu(resource.RUSAGE_SELF)
            t0 = time.perf_counter()
            a = np.empty((k_cpp, 3), np.int32)
            a.fill(1)
            fill.append(time.perf_counter() - t0)
            fill_cpu.append(cpu(resource.RUSAGE_SELF) - c0)
            del a
            time.sleep(3)
            c0 = cpu(resource.RUSAGE_SELF)
            t0 = time.perf_counter()
            triples = exactgrasp.fc_triples(contacts)
            py.append(time.perf_counter() - t0)
            py_cpu.append(cpu(resource.RUSAGE_SELF) - c0)
            k_py = len(triples)
            del triples
        same = "same K" if k_cpp == k_py else f"DIFFERENT K ({k_cpp} vs {k_py})"
        print(f"n={n} K={k_py} {same}\n"
              f"  wall: engine alone {fmt(cpp)} s, fc_triples {fmt(py)} s, ratio of medians {ratio(py, cpp):.3f}\n"
              f"  cpu:  engine alone {fmt(cpp_cpu)} s, fc_triples {fmt(py_cpu)} s, ratio of medians "
              f"{ratio(py_cpu, cpp_cpu):.3f}\n"
              f"  numpy: a fresh (K, 3) int32 array filled once {fmt(fill)} s wall, {fmt(fill_cpu)} s cpu", flush=True)
sys.exit(0)
