#!/usr/bin/env python3
"""Float peers of the Ferrari-Canny epsilon as GraspIt! and Dex-Net define it (docs/quality.md),
written the way those planners compute it: double wrenches, a convex hull, the smallest facet
distance. The hull here is a brute force over point triples with a relative tolerance (the role
qhull plays for them); a value is only as good as its doubles, which `exactgrasp verify
--quality-column quality --tolerate-quality EPS` checks against the exact eps.

    float_quality.py [--convention graspit|dexnet] [--metric L1|Linf] [--center X Y]
                     [--torque-scaling S] [--top K] [--bug unit-edge] CONTACTS

graspit: forces with unit normal component (n + mu t), torques about the center divided by the
largest distance from the center to a contact (GraspIt!'s maxRadius, the contacts standing in for
the surface); L1 (the hull of the union) or Linf (the Minkowski sum). dexnet: the same forces,
torques multiplied by torque_scaling (default 1), L1 only (ferrari_canny_L1). Output: a CSV
header "i,j,k,quality" and one row per triple with eps > 0 (0-based, lexicographic; --top K: the
K largest, best first). --bug unit-edge normalises the edges to unit length instead (a convention
mix-up the verifier must catch).
"""
import argparse
import itertools
import math
import sys
from fractions import Fraction

import numpy as np

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from float_planner import read_contacts  # noqa: E402  (the same reader as the FC peer)


def forces(edges, unit_edge):
    """The two edge forces of a contact: unit normal component (n̂ ± mu n̂⊥), or unit length."""
    l, r = np.array(edges[0], float), np.array(edges[1], float)
    if unit_edge:
        return [l / np.linalg.norm(l), r / np.linalg.norm(r)]
    b = l / np.linalg.norm(l) + r / np.linalg.norm(r)
    n = b / np.linalg.norm(b)
    return [l / l.dot(n), r / r.dot(n)]


def eps(points):
    """Radius of the largest origin-centred ball in conv(points): 0 unless the origin is inside."""
    pts = np.asarray(points, float)
    scale = max(1.0, float(np.abs(pts).max()))
    best = math.inf
    found = False
    for a, b, c in itertools.combinations(range(len(pts)), 3):
        nrm = np.cross(pts[b] - pts[a], pts[c] - pts[a])
        ln = np.linalg.norm(nrm)
        if ln < 1e-12 * scale * scale:
            continue
        nrm = nrm / ln
        d = (pts - pts[a]) @ nrm
        tol = 1e-12 * scale
        if (d <= tol).all():
            h = float(nrm @ pts[a])
        elif (d >= -tol).all():
            h = float(-nrm @ pts[a])
        else:
            continue
        found = True
        if h <= tol:
            return 0.0
        best = min(best, h)
    return best if found else 0.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--convention", choices=["graspit", "dexnet"], default="dexnet")
    ap.add_argument("--metric", choices=["L1", "Linf"], default="L1")
    ap.add_argument("--center", nargs=2, default=["0", "0"])
    ap.add_argument("--torque-scaling", default="1")
    ap.add_argument("--top", type=int, default=0)
    ap.add_argument("--bug", choices=["unit-edge"])
    ap.add_argument("contacts")
    args = ap.parse_args()
    if args.convention == "dexnet" and args.metric != "L1":
        ap.error("dexnet: ferrari_canny_L1 only")
    contacts = read_contacts(args.contacts)
    cx, cy = (float(Fraction(v)) for v in args.center)
    if args.convention == "graspit":
        scale = 1.0 / max(math.hypot(p[0] - cx, p[1] - cy) for p, _ in contacts)
    else:
        scale = float(Fraction(args.torque_scaling))
    rows = []
    for g in itertools.combinations(range(len(contacts)), 3):
        ws = []
        for c in g:
            p, edges = contacts[c]
            per = []
            for f in forces(edges, args.bug == "unit-edge"):
                per.append((f[0], f[1], ((p[0] - cx) * f[1] - (p[1] - cy) * f[0]) * scale))
            ws.append(per)
        if args.metric == "L1":
            pts = [w for per in ws for w in per]
        else:
            pts = [tuple(np.sum([x for x in choice if x is not None] or [(0.0, 0.0, 0.0)], axis=0))
                   for choice in itertools.product(*[[None, *per] for per in ws])]
        e = eps(pts)
        if e > 0:
            rows.append((e, g))
    if args.top:
        rows = sorted(rows, key=lambda r: -r[0])[: args.top]
    out = ["i,j,k,quality"] + [f"{g[0]},{g[1]},{g[2]},{e!r}" for e, g in rows]
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
