#!/usr/bin/env python3
"""mengine_fc.py: the force-closure test of a manipulation course (Zackory/mengine,
examples/lecture19_forceclosure.py: is_force_closure(W), scipy's linprog on the contact screws),
asked about every triple of a suite case. The functions are loaded from the user's checkout
(contrib/peers/common/peer_input.py load_functions: only those definitions, not the lecture's
example code); nothing of mengine is in this repository.

    mengine_fc.py MENGINE_CHECKOUT CONTACTS.txt

Each contact becomes the course's friction cone (friction_cone_2d(mu, normal): the two edges),
each edge the course's contact screw (contact_screw_2d), and a triple is FC when
is_force_closure of its six screws is true. What is_force_closure prints goes to stderr. Output:
the FC triples, 0-based, one per line. Bad input or a wrong checkout: exit 2.
"""
import contextlib
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import peer_input  # noqa: E402

LECTURE = "examples/lecture19_forceclosure.py"


def main(argv):
    """Loads the course's functions, tests every triple, prints the FC ones."""
    if len(argv) != 3:
        print("usage: mengine_fc.py MENGINE_CHECKOUT CONTACTS.txt", file=sys.stderr)
        return 2
    import numpy as np
    import scipy
    import scipy.optimize  # the lecture calls scipy.optimize.linprog after `import scipy`
    try:
        names = ["contact_screw_2d", "friction_cone_2d", "is_force_closure"]
        f = peer_input.load_functions(os.path.join(argv[1], LECTURE), names, {"np": np, "scipy": scipy, "os": os})
        contacts = peer_input.read_tool(argv[2])
    except peer_input.InputError as e:
        print(f"mengine_fc.py: {e}", file=sys.stderr)
        return 2
    screws = []
    for x, y, nx, ny, mu in contacts:
        left, right = f["friction_cone_2d"](mu, np.array([nx, ny]))
        screws.append([f["contact_screw_2d"]([x, y], left), f["contact_screw_2d"]([x, y], right)])
    n = len(contacts)
    for i in range(n):
        for j in range(i + 1, n):
            for k in range(j + 1, n):
                with contextlib.redirect_stdout(sys.stderr):
                    fc = f["is_force_closure"](screws[i] + screws[j] + screws[k])
                if fc:
                    print(i, j, k, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
