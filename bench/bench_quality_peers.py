#!/usr/bin/python3
"""The float peers of the Ferrari-Canny epsilon (tests/peers/float_quality.py: GraspIt!'s and
Dex-Net's definitions in doubles) against the exact eps, per fuzz family (docs/benchmarks.md
"Grasp quality: the float peers per family").

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_quality_peers.py [--bin build/exactgrasp]
        [--seeds 1,2] [--min-n 4] [--max-n 7] [--families a1,generic,...]

For each family and seed the case `exactgrasp.generate(family, seed, min_n, max_n)` is written
as text, each peer lists its triples with eps > 0 and its value, and `exactgrasp verify --json
--columns i,j,k --quality-column quality` (with the peer's conventions: Dex-Net `--torque-scaling
1`, GraspIt! `--torque-scale max-radius`, both unit normal components, L1) gives the exact eps of
every listed triple and the Kendall distance of the peer's ranking. Per family and peer: the
largest relative error |reported - eps| / eps over the listed FC triples (eps from the exact value
or the midpoint of its 10^-20 enclosure), the listed triples that are not FC (eps = 0, reported
> 0), the FC triples the peer left out (verify's missing), and the Kendall distance (discordant
pairs / pairs, exact ties not counted), summed over the seeds. Prints a Markdown table.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
from fractions import Fraction

import exactgrasp as eg

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PEER = os.path.join(SOURCE, "tests", "peers", "float_quality.py")
PEERS = {  # name: (the peer's options, verify's quality options for the same conventions)
    "Dex-Net": (["--convention", "dexnet"], ["--torque-scaling", "1"]),
    "GraspIt!": (["--convention", "graspit"], ["--torque-scale", "max-radius"]),
}


def exact_eps(g):
    """eps of a verify --json quality row: exact, or the midpoint of its enclosure."""
    return Fraction(g["eps"]) if g["eps"] is not None else (Fraction(g["lower"]) + Fraction(g["upper"])) / 2


def one(binary, contacts, peer):
    """(max relative error, not-FC listed, FC missing, inversions, pairs) of a peer on one file."""
    peer_opts, verify_opts = PEERS[peer]
    listed = subprocess.run([sys.executable, PEER, *peer_opts, contacts], capture_output=True, text=True, check=True).stdout
    path = contacts + ".peer.csv"
    with open(path, "w") as f:
        f.write(listed)
    r = subprocess.run([binary, "verify", "--json", "--digits", "20", "--columns", "i,j,k", "--quality-column", "quality",
                        *verify_opts, contacts, path], capture_output=True, text=True)
    if r.returncode not in (0, 1):
        raise SystemExit(f"verify exited {r.returncode}: {r.stderr}")
    report = json.loads(r.stdout)
    q = report["quality"]
    worst, not_fc = Fraction(0), 0
    for g in q["grasps"]:
        if not g["fc"]:
            not_fc += 1
            continue
        e = exact_eps(g)
        worst = max(worst, abs(Fraction(g["reported"]) - e) / e)
    missing = report["missing"]
    return worst, not_fc, missing, q["inversions"], q["pairs"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", default=os.path.join(SOURCE, "build", "exactgrasp"))
    ap.add_argument("--seeds", default="1,2")
    ap.add_argument("--min-n", type=int, default=4)
    ap.add_argument("--max-n", type=int, default=7)
    ap.add_argument("--families", default="")
    args = ap.parse_args()
    families = args.families.split(",") if args.families else eg.families()
    seeds = [int(s) for s in args.seeds.split(",")]
    print("| family | " + " | ".join(f"{p}: max rel. error, not FC listed, FC missing, Kendall" for p in PEERS) + " |")
    print("|---|" + "---|" * len(PEERS))
    totals = {p: [Fraction(0), 0, 0, 0, 0] for p in PEERS}
    with tempfile.TemporaryDirectory() as tmp:
        for fam in families:
            cells = []
            for p in PEERS:
                acc = [Fraction(0), 0, 0, 0, 0]
                for s in seeds:
                    path = os.path.join(tmp, f"{fam}-{s}.txt")
                    with open(path, "w") as f:
                        f.write(eg.generate(fam, s, min_n=args.min_n, max_n=args.max_n).contacts.text())
                    w, nf, miss, inv, pairs = one(args.bin, path, p)
                    acc = [max(acc[0], w), acc[1] + nf, acc[2] + miss, acc[3] + inv, acc[4] + pairs]
                t = totals[p]
                totals[p] = [max(t[0], acc[0]), t[1] + acc[1], t[2] + acc[2], t[3] + acc[3], t[4] + acc[4]]
                kendall = f"{acc[3]}/{acc[4]}" if acc[4] else "-"
                cells.append(f"{float(acc[0]):.1e}, {acc[1]}, {acc[2]}, {kendall}")
            print(f"| {fam} | " + " | ".join(cells) + " |", flush=True)
    cells = [f"{float(t[0]):.1e}, {t[1]}, {t[2]}, {t[3]}/{t[4]}" for t in totals.values()]
    print("| **all** | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
