#!/usr/bin/env python3
"""dexnet_fc.py: Dex-Net's antipodal force-closure test (BerkeleyAutomation/dex-net,
src/dexnet/grasping/quality.py: PointGraspMetrics3D.force_closure(c1, c2, friction_coef), the
test its antipodal grasp sampler uses), asked about every pair of a suite case embedded in z = 0.
The method is loaded from the user's checkout (contrib/peers/common/peer_input.py
load_functions: only that definition; the module's imports of meshpy, mayavi and the rest are
not needed for it); nothing of Dex-Net is in this repository.

    dexnet_fc.py DEXNET_CHECKOUT CONTACTS.txt     # the FC pairs, 0-based, one per line
    dexnet_fc.py --applicable SUITE_VERSION_DIR   # the cases it applies to, comma-separated

Dex-Net's test takes one friction coefficient for the grasp, so it applies to the cases whose
contacts all have the same mu (decided exactly: 293 of suite v1's 997); on any other case this
exits 2 saying so. A contact is a Contact3D as Dex-Net sees it: point (x, y, 0) and its outward
normal (Dex-Net negates it to the inward one), with the default use_abs_value=True. Score it with
`suite run --pairs --case "$(dexnet_fc.py --applicable DIR/v1)"`. Bad input: exit 2.
"""
import os
import sys
import types

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import peer_input  # noqa: E402

QUALITY = "src/dexnet/grasping/quality.py"


def applicable(version_dir):
    """The names of the cases of a suite version (its manifest order) whose contacts share one mu."""
    names = []
    with open(os.path.join(version_dir, "manifest"), encoding="utf-8") as f:
        for line in f.read().splitlines()[1:]:
            name = line.split(" ", 1)[0]
            if peer_input.same_mu(peer_input.read_exact(os.path.join(version_dir, "cases", name + ".txt"))):
                names.append(name)
    return names


def main(argv):
    """The FC pairs of one case, or the list of the cases the test applies to."""
    if len(argv) != 3:
        print("usage: dexnet_fc.py DEXNET_CHECKOUT CONTACTS.txt | --applicable SUITE_VERSION_DIR", file=sys.stderr)
        return 2
    try:
        if argv[1] == "--applicable":
            print(",".join(applicable(argv[2])))
            return 0
        import numpy as np
        name = "PointGraspMetrics3D.force_closure"
        force_closure = peer_input.load_functions(os.path.join(argv[1], QUALITY), [name], {"np": np})[name]
        exact = peer_input.read_exact(argv[2])
        if not peer_input.same_mu(exact):
            raise peer_input.InputError(f"{argv[2]}: the contacts have different friction coefficients; Dex-Net's "
                                        "test takes one (select the cases with --applicable)")
        contacts = peer_input.read_tool(argv[2])
    except (peer_input.InputError, OSError) as e:
        print(f"dexnet_fc.py: {e}", file=sys.stderr)
        return 2
    mu = contacts[0][4]
    c3 = [types.SimpleNamespace(point=np.array([x, y, 0.0]), normal=np.array([-nx, -ny, 0.0]))
          for x, y, nx, ny, _ in contacts]
    for i in range(len(c3)):
        for j in range(i + 1, len(c3)):
            if force_closure(c3[i], c3[j], mu):
                print(i, j, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
