#!/usr/bin/python3
"""The Python module's fc_triples against the command line, side by side (docs/benchmarks.md).

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--repeat R] [--threads T,T...] [n ...]
    (default: n = 2000, T = 1)

For each n, build/bench/bench_polygon writes bench_engine's polygon (V = 16, mu = 1/10). Then, for
each T and R rounds, alternating, in one run:
  count   `exactgrasp enumerate --count --threads T FILE`: the engine alone (no output);
  npy     `exactgrasp enumerate --format npy --threads T -o OUT FILE`: the same (K, 3) array,
          written by the command line to a file (OUT is deleted after each round);
  module  exactgrasp.fc_triples(contacts, threads=T) in this process: the same engine through the
          same driver, every triple stored into the (K, 3) int32 numpy array.
The command line's times include reading the contact file and starting the process (a few
milliseconds for these files); the module's excludes reading it. Wall-clock seconds and CPU seconds
(user + system, from getrusage: the children's for the command line, this process's for the
module) are both printed, with the ratios of the medians: module / count and module / npy, and the
system part of the CPU time (the kernel providing fresh pages, writing the file). On a loaded
machine the CPU times are the steadier comparison. The byte-for-byte equality of the npy
file's body and the module's array is checked in the first round.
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
cli = os.path.join(root, "build", "exactgrasp")

ap = argparse.ArgumentParser()
ap.add_argument("--repeat", type=int, default=3)
ap.add_argument("--threads", default="1", help="comma-separated thread counts, e.g. 1,2")
ap.add_argument("--pause", type=float, default=3, help="seconds between runs (freed pages go back to the kernel)")
ap.add_argument("n", type=int, nargs="*", default=[2000])
args = ap.parse_args()


def cpu(who):
    r = resource.getrusage(who)
    return r.ru_utime + r.ru_stime


def sys_time(who):
    return resource.getrusage(who).ru_stime


def fmt(ts):
    return " ".join(f"{t:.2f}" for t in ts)


def median(ts):
    return sorted(ts)[len(ts) // 2]


def child(cmd):
    c0, s0 = cpu(resource.RUSAGE_CHILDREN), sys_time(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return time.perf_counter() - t0, cpu(resource.RUSAGE_CHILDREN) - c0, sys_time(resource.RUSAGE_CHILDREN) - s0, out


print(f"load average at start: {os.getloadavg()}", flush=True)
with tempfile.TemporaryDirectory() as tmp:
    for n in args.n:
        path = os.path.join(tmp, f"polygon-{n}.txt")
        npy = os.path.join(tmp, f"polygon-{n}.npy")
        subprocess.run([tool, "--write", str(n), path], check=True)
        contacts = exactgrasp.read(path)
        for threads in [int(t) for t in args.threads.split(",")]:
            t = {"count": ([], [], []), "npy": ([], [], []), "module": ([], [], [])}
            k_count = k_module = None
            for round_ in range(args.repeat):
                wall, cpu_s, sys_s, out = child([cli, "enumerate", "--count", "--threads", str(threads), path])
                t["count"][0].append(wall), t["count"][1].append(cpu_s), t["count"][2].append(sys_s)
                k_count = int(out)
                time.sleep(args.pause)
                wall, cpu_s, sys_s, _ = child([cli, "enumerate", "--format", "npy", "--threads", str(threads), "-o", npy,
                                               path])
                t["npy"][0].append(wall), t["npy"][1].append(cpu_s), t["npy"][2].append(sys_s)
                time.sleep(args.pause)
                c0, s0 = cpu(resource.RUSAGE_SELF), sys_time(resource.RUSAGE_SELF)
                t0 = time.perf_counter()
                triples = exactgrasp.fc_triples(contacts, threads=threads)
                t["module"][0].append(time.perf_counter() - t0)
                t["module"][1].append(cpu(resource.RUSAGE_SELF) - c0)
                t["module"][2].append(sys_time(resource.RUSAGE_SELF) - s0)
                k_module = len(triples)
                if round_ == 0:
                    on_disk = np.load(npy, mmap_mode="r")
                    same = on_disk.shape == triples.shape and np.array_equal(on_disk, triples)
                    del on_disk
                del triples
                os.unlink(npy)
                time.sleep(args.pause)
            check = "same K" if k_count == k_module else f"DIFFERENT K ({k_count} vs {k_module})"
            print(f"n={n} threads={threads} K={k_module} {check}, npy file {'==' if same else '!='} module array")
            for what, i in (("wall", 0), ("cpu", 1)):
                m = {k: median(v[i]) for k, v in t.items()}
                print(f"  {what:4}: count {fmt(t['count'][i])} s | npy {fmt(t['npy'][i])} s | "
                      f"module {fmt(t['module'][i])} s | module/count {m['module'] / m['count']:.3f}, "
                      f"module/npy {m['module'] / m['npy']:.3f}, npy/count {m['npy'] / m['count']:.3f}")
            print(f"  of the cpu, system (the kernel: fresh pages, the file): count {fmt(t['count'][2])} s | "
                  f"npy {fmt(t['npy'][2])} s | module {fmt(t['module'][2])} s")
            sys.stdout.flush()
print(f"load average at end: {os.getloadavg()}")
sys.exit(0)
