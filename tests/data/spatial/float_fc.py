"""A float 3-D force-closure checker, as planners write one: the wrenches in doubles, scipy's LP
(sum lambda w = 0, lambda >= 1) and numpy's rank with a tolerance. It is the outside tool of
test_spatial_cli's `fuzz --spatial --against` test; `--bug` plants a bug (the torque about z is
dropped), which the fuzzer must find and shrink.

    /usr/bin/python3 float_fc.py [--bug] [--fingers K] CONTACTS.json     prints the FC grasps
"""
import itertools
import json
import sys
from fractions import Fraction

import numpy as np
from scipy.optimize import linprog


def wrenches(c):
    p = np.array([float(Fraction(x)) for x in c["p"]])
    n = np.array([float(Fraction(x)) for x in c["n"]]) if "n" in c else None
    gamma = float(Fraction(c.get("gamma", "0")))
    out = []
    for e in c["edges"]:
        e = np.array([float(Fraction(x)) for x in e])
        t = np.cross(p, e)
        if gamma > 0:
            k = gamma * np.dot(e, n) / np.dot(n, n)
            out += [np.r_[e, t + k * n], np.r_[e, t - k * n]]
        else:
            out.append(np.r_[e, t])
    return out


def main(argv):
    bug = "--bug" in argv
    fingers = int(argv[argv.index("--fingers") + 1]) if "--fingers" in argv else 3
    path = argv[-1]
    with open(path) as f:
        contacts = [wrenches(c) for c in json.load(f)["contacts"]]
    rows = 5 if bug else 6
    for g in itertools.combinations(range(len(contacts)), fingers):
        W = np.array([w[:rows] for i in g for w in contacts[i]]).T
        if np.linalg.matrix_rank(W, tol=1e-9) < rows:
            continue
        res = linprog(np.zeros(W.shape[1]), A_eq=W, b_eq=np.zeros(rows), bounds=[(1, None)] * W.shape[1], method="highs")
        if res.status == 0:
            print(*g)


main(sys.argv[1:])
