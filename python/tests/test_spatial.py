"""Spatial contact sets from Python (docs/python.md "Spatial grasps", docs/spatial.md): (n, 3)
positions, normals and mu or (n, m, 3) edges, soft fingers; the same answers as the command."""
import os
import subprocess
from fractions import Fraction

import numpy as np
import pytest

import exactgrasp as eg

SOURCE = os.environ.get("EXACTGRASP_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("EXACTGRASP_BINARY")
CUBE = os.path.join(SOURCE, "tests", "data", "spatial", "cube6.txt")

# The cube [-1, 1]^3 with a contact at each face centre, inward normals.
POS = [(-1, 0, 0), (1, 0, 0), (0, -1, 0), (0, 1, 0), (0, 0, -1), (0, 0, 1)]
NRM = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]


def corner(g):
    """One contact from each pair of opposite faces: the triples that are not FC."""
    return len({i // 2 for i in g}) == 3


def test_cube_triples_and_pairs_from_arrays():
    c = eg.contacts(np.array(POS), np.array(NRM), Fraction(1, 2))
    assert isinstance(c, eg.SpatialContacts) and len(c) == 6 and c.edge_counts() == [4] * 6
    t = eg.fc_triples(c)
    want = [g for g in ((i, j, k) for i in range(6) for j in range(i + 1, 6) for k in range(j + 1, 6)) if not corner(g)]
    assert t.shape == (12, 3) and [tuple(r) for r in t.tolist()] == want
    assert eg.fc_pairs(c).shape == (0, 2)  # hard pairs never resist torque about their line
    assert eg.fc_grasps(c, 4).shape == (15, 4)
    assert eg.fc_grasps(c, 3, threads=2).tolist() == t.tolist()
    assert eg.is_force_closure(c, [0, 1, 2]) and not eg.is_force_closure(c, [0, 2, 4])


def test_the_same_answers_as_the_command():
    c = eg.read(CUBE)
    assert isinstance(c, eg.SpatialContacts)
    if BINARY:
        out = subprocess.run([BINARY, "enumerate", "--fingers", "4", CUBE], capture_output=True, text=True, check=True).stdout
        assert [list(map(int, l.split())) for l in out.splitlines()] == eg.fc_grasps(c, 4).tolist()


def test_soft_fingers_and_explicit_edges():
    # Two opposite soft fingers: FC (torsion about the normal); hard: not FC; mu = 0 soft: not FC.
    p = [(-1, 0, 0), (1, 0, 0)]
    n = [(1, 0, 0), (-1, 0, 0)]
    assert eg.fc_pairs(eg.contacts(p, n, "1/2", gamma="1/10")).tolist() == [[0, 1]]
    assert eg.fc_pairs(eg.contacts(p, n, "1/2")).tolist() == []
    assert eg.fc_pairs(eg.contacts(p, n, 0, gamma="1/10")).tolist() == []
    # explicit edges (n, m, 3): the same 4-edge pyramids as mu = 1/2
    e = [[(1, 0, Fraction(1, 2)), (1, Fraction(-1, 2), 0), (1, 0, Fraction(-1, 2)), (1, Fraction(1, 2), 0)],
         [(-1, 0, Fraction(-1, 2)), (-1, Fraction(-1, 2), 0), (-1, 0, Fraction(1, 2)), (-1, Fraction(1, 2), 0)]]
    assert eg.fc_pairs(eg.contacts(p, n, edges=e, gamma=Fraction(1, 10))).tolist() == [[0, 1]]
    # a float is its exact binary value: 0.1 is not 1/10, and still a valid gamma
    assert eg.fc_pairs(eg.contacts(p, n, 0.5, gamma=0.1)).tolist() == [[0, 1]]


def test_errors_name_the_field():
    with pytest.raises(eg.InputError, match=r"contacts\[1\]\.mu: the friction coefficient mu must be >= 0, got -1"):
        eg.contacts(POS[:2], NRM[:2], [1, -1])
    with pytest.raises(eg.InputError, match="the normal is the zero vector"):
        eg.contacts(POS[:1], [(0, 0, 0)], 1)
    with pytest.raises(eg.InputError, match="edge count must be an integer from 3 to 64, got 2"):
        eg.contacts(POS[:1], NRM[:1], 1, edges_count=2)
    with pytest.raises(eg.InputError, match="expected an array of shape"):
        eg.contacts(POS, NRM[:2], 1)
    with pytest.raises(eg.InputError, match="fingers: expected an integer from 2 to 8, got 9"):
        eg.fc_grasps(eg.read(CUBE), 9)
