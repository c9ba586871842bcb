#!/usr/bin/env python3
"""A small floating-point force-closure planner, written the way a planner author writes one.

It is the planner of docs/planners.md: every triple of contacts whose normalised margin (the
margin of docs/formats.md, computed here in doubles) exceeds EPS is reported as force closure.
It is right up to its epsilon: it can only disagree with the exact answer where the exact margin
m has |m| <= EPS (plus rounding far below that), which `exactgrasp verify --tolerate-margin EPS`
tolerates.

    float_planner.py [--eps EPS] [--one-based] [--csv] [--top K] [--bug skip-last|accept-boundary] CONTACTS

CONTACTS is a contact set as JSON (docs/formats.md: "p" with "n"/"mu" or "edges") or plain text
("x y nx ny mu" or "x y lx ly rx ry" per line). Output on stdout: one FC triple per line, indices
ascending, 0-based (--one-based: 1-based); --csv writes a header "rank,i,j,k,margin" and one CSV
row per triple; --top K keeps the K triples of largest margin, best first (a top-k planner).
--bug seeds a real bug for the tests: skip-last never looks at the last contact (an off-by-one);
accept-boundary reports every triple with margin > -EPS (counts the boundary as FC).
"""
import argparse
import itertools
import json
import sys
from fractions import Fraction


def number(text):
    # docs/formats.md numbers: integers, decimals with exponents, fractions; as doubles.
    return float(Fraction(str(text)))


def read_contacts(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    contacts = []
    if text.lstrip().startswith("{"):
        for c in json.loads(text)["contacts"]:
            p = [number(v) for v in c["p"]]
            if "edges" in c:
                edges = [[number(v) for v in e] for e in c["edges"]]
            else:
                n = [number(v) for v in c["n"]]
                mu = number(c["mu"])
                edges = [[n[0] - mu * n[1], n[1] + mu * n[0]], [n[0] + mu * n[1], n[1] - mu * n[0]]]
            contacts.append((p, edges))
        return contacts
    for line in text.splitlines():
        line = line.split("#", 1)[0].replace(",", " ").split()
        if not line:
            continue
        v = [number(x) for x in line]
        p = v[0:2]
        if len(v) == 5:
            n, mu = v[2:4], v[4]
            edges = [[n[0] - mu * n[1], n[1] + mu * n[0]], [n[0] + mu * n[1], n[1] - mu * n[0]]]
        else:
            edges = [v[2:4], v[4:6]]
        contacts.append((p, edges))
    return contacts


def wrenches(contacts, grasp):
    out = []
    for c in grasp:
        p, edges = contacts[c]
        for f in edges:
            w = (f[0], f[1], p[0] * f[1] - p[1] * f[0])
            s = abs(w[0]) + abs(w[1]) + abs(w[2])
            out.append((w[0] / s, w[1] / s, w[2] / s))
    return out


def margin(u):
    """min over v with max-norm 1 of max over wrenches of -v.u: vertex enumeration per cube face."""
    best = None
    m = len(u)
    for c in range(3):
        a, b = (c + 1) % 3, (c + 2) % 3
        for sigma in (1.0, -1.0):
            al = [-sigma * w[c] for w in u]
            be = [-w[a] for w in u]
            ga = [-w[b] for w in u]

            def h(x, y):
                return max(al[k] + be[k] * x + ga[k] * y for k in range(m))

            cands = [(x, y) for x in (-1.0, 1.0) for y in (-1.0, 1.0)]
            for k in range(m):
                for l in range(k + 1, m):
                    db, dg, da = be[k] - be[l], ga[k] - ga[l], al[l] - al[k]
                    for e in (-1.0, 1.0):
                        if dg != 0:
                            cands.append((e, (da - db * e) / dg))
                        if db != 0:
                            cands.append(((da - dg * e) / db, e))
                    for q in range(l + 1, m):
                        db2, dg2, da2 = be[k] - be[q], ga[k] - ga[q], al[q] - al[k]
                        det = db * dg2 - dg * db2
                        if det != 0:
                            cands.append(((da * dg2 - dg * da2) / det, (db * da2 - da * db2) / det))
            for x, y in cands:
                if -1.0 <= x <= 1.0 and -1.0 <= y <= 1.0:
                    v = h(x, y)
                    if best is None or v < best:
                        best = v
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--eps", type=float, default=1e-9)
    ap.add_argument("--one-based", action="store_true")
    ap.add_argument("--csv", action="store_true")
    ap.add_argument("--top", type=int, default=0)
    ap.add_argument("--bug", choices=["skip-last", "accept-boundary"])
    ap.add_argument("contacts")
    args = ap.parse_args()
    contacts = read_contacts(args.contacts)
    n = len(contacts) - (1 if args.bug == "skip-last" else 0)
    found = []
    for g in itertools.combinations(range(n), 3):
        d = margin(wrenches(contacts, g))
        fc = d > -args.eps if args.bug == "accept-boundary" else d > args.eps
        if fc:
            found.append((d, g))
    if args.top:
        found.sort(key=lambda t: -t[0])
        found = found[: args.top]
    base = 1 if args.one_based else 0
    out = sys.stdout
    if args.csv:
        out.write("rank,i,j,k,margin\n")
    for rank, (d, g) in enumerate(found, 1):
        idx = [str(c + base) for c in g]
        out.write(f"{rank},{','.join(idx)},{d:.17g}\n" if args.csv else " ".join(idx) + "\n")


if __name__ == "__main__":
    main()
