#!/usr/bin/env python3
"""The adapters of contrib/peers against the real tools (docs/suite.md "Scorecards"): each is built
or loaded from the user's checkout and scored by `exactgrasp suite run` on a few cases whose
outcomes the recorded scorecard names: KrisLibrary aborts (every case a crash, signal 6, the run
goes on), Move3D passes, fails on the boundary and times out on a large grid without stopping the
run, the course's linprog test and Dex-Net's antipodal test report non-FC grasps.

    real_peers.py EXACTGRASP SOURCE_DIR BUILD_DIR

The checkouts are found in $EXACTGRASP_PEER_SOURCES (a directory holding KrisLibrary, libmove3d,
mengine and dex-net, each at the commit contrib/peers/README.md pins). Without it, or without any
checkout at its pinned commit, the test is skipped (exit 77, saying what is missing): CI has no
network. A checkout at another commit is skipped too, named.
"""
import os
import re
import subprocess
import sys

PINNED = {  # directory: commit (contrib/peers/README.md)
    "KrisLibrary": "f1c9ba76e287d9a3966b1ab3f870fa96e159ef7f",
    "libmove3d": "1dee34ed99772a6653692dc0d49239872696436c",
    "mengine": "bdcc84c634c91d68826839fe9190d1b8033df227",
    "dex-net": "cccf93319095374b0eefc24b8b6cd40bc23966d2",
}
PYTHON = "/usr/bin/python3"
failures = []


def check(condition, what, output=""):
    """Records a failed expectation (with the output it was read from)."""
    if not condition:
        failures.append(what)
        print(f"FAIL: {what}\n{output[-3000:]}", flush=True)


def suite_run(exactgrasp, command, *options):
    """`exactgrasp suite run --against COMMAND OPTIONS`: (exit status, stdout)."""
    r = subprocess.run([exactgrasp, "suite", "run", "--against", command, *options], capture_output=True, text=True,
                       timeout=600)
    return r.returncode, r.stdout + r.stderr


def present(peers, name):
    """The checkout of `name` if it is there at its pinned commit, else None (saying why)."""
    path = os.path.join(peers, name)
    if not os.path.isdir(path):
        print(f"skip {name}: {path} is missing (git clone it, then check out {PINNED[name]})")
        return None
    head = subprocess.run(["git", "-C", path, "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    if head != PINNED[name]:
        print(f"skip {name}: {path} is at {head or '(not a git checkout)'}, not the pinned {PINNED[name]}")
        return None
    return path


def main(argv):
    exactgrasp, source, build = argv[1:4]
    peers = os.environ.get("EXACTGRASP_PEER_SOURCES", "")
    if not peers or not os.path.isdir(peers):
        print("SKIP: no peer checkouts: set EXACTGRASP_PEER_SOURCES to a directory holding KrisLibrary, libmove3d, "
              "mengine and dex-net at the commits of contrib/peers/README.md")
        return 77
    contrib = os.path.join(source, "contrib", "peers")
    driver = os.path.join(contrib, "common", "run_driver.sh")
    ran = 0

    if (kl := present(peers, "KrisLibrary")):
        ran += 1
        out = os.path.join(build, "krislibrary")
        b = subprocess.run([os.path.join(contrib, "krislibrary", "build.sh"), kl, out], capture_output=True, text=True)
        check(b.returncode == 0, "KrisLibrary: build.sh", b.stdout + b.stderr)
        # Every call aborts (GLPK: an LP with 0 rows): each case a crash named with its signal, and
        # the run goes on to the end; a case of 2 contacts asks nothing and passes.
        status, text = suite_run(exactgrasp, f"{driver} {{contacts.txt}} {out}/klampt_fc", "--tags", "family:errata")
        check(status == 1, "KrisLibrary: exit 1", text)
        check("RESULT: pass 0 fail 0 tolerated 0 timeout 0 crash 6 of 6 " in text, "KrisLibrary: 6 crashes of 6", text)
        crashes = re.findall(r"^crash +errata-\S+ .*signal 6: Aborted.*glp_add_rows: nrs = 0; invalid number of rows", text,
                             re.M)
        check(len(crashes) == 6, "KrisLibrary: every case aborted in glp_add_rows, named", text)
        status, text = suite_run(exactgrasp, f"{driver} {{contacts.txt}} {out}/klampt_fc", "--case",
                                 "reg-near-a1-c9a383e02ed85537,errata-E3-missed-41472311689639ee")
        check("RESULT: pass 1 fail 0 tolerated 0 timeout 0 crash 1 of 2 " in text, "KrisLibrary: n = 2 passes", text)

    if (m3d := present(peers, "libmove3d")):
        ran += 1
        out = os.path.join(build, "move3d")
        b = subprocess.run([os.path.join(contrib, "move3d", "build.sh"), m3d, out], capture_output=True, text=True)
        check(b.returncode == 0, "Move3D: build.sh", b.stdout + b.stderr)
        status, text = suite_run(exactgrasp, f"{driver} {{contacts.txt}} {out}/move3d_fc", "--tags", "family:errata")
        check(status == 1 and "RESULT: pass 4 fail 2 tolerated 0 timeout 0 crash 0 of 6 " in text,
              "Move3D: errata pass 4 fail 2", text)
        check(re.search(r"^fail +errata-E1-unsound-e2b44483e9196676 .*missing 0 extra 1\n  extra 0 1 2: reason on-boundary:",
                        text, re.M), "Move3D: E1-unsound's triple on the boundary called FC", text)
        # The 316-contact grid needs 5 million LPs: a timeout, and the next case is still scored.
        status, text = suite_run(exactgrasp, f"{driver} {{contacts.txt}} {out}/move3d_fc", "--timeout", "2", "--case",
                                 "grid-d4ab16a895a1e82a,errata-E1-missed-de89af3ff3322b75")
        check(status == 1 and "RESULT: pass 1 fail 0 tolerated 0 timeout 1 crash 0 of 2 " in text,
              "Move3D: a timeout on the large grid, the run goes on", text)
        check(re.search(r"^timeout +grid-d4ab16a895a1e82a .*no answer within 2 s", text, re.M), "Move3D: timeout named", text)

    if (me := present(peers, "mengine")):
        ran += 1
        command = f"{PYTHON} {contrib}/mengine/mengine_fc.py {me} {{contacts.txt}}"
        status, text = suite_run(exactgrasp, command, "--tags", "family:errata")
        check(status == 1 and "RESULT: pass 3 fail 3 tolerated 0 timeout 0 crash 0 of 6 " in text,
              "mengine: errata pass 3 fail 3", text)
        check(len(re.findall(r"^  extra 0 1 2: reason on-boundary:", text, re.M)) == 3, "mengine: boundary extras", text)
        # linprog's default bounds x >= 0: a triple that is clearly not FC is called FC.
        status, text = suite_run(exactgrasp, command, "--case", "a1-2fe223cd9d380b99")
        check(re.search(r"^fail +a1-2fe223cd9d380b99 .*missing 0 extra 8\n  extra 0 1 2: reason not-fc: .*margin -1/19",
                        text, re.M), "mengine: a clearly non-FC extra (margin -1/19)", text)

    if (dn := present(peers, "dex-net")):
        ran += 1
        script = os.path.join(contrib, "dexnet", "dexnet_fc.py")
        listed = subprocess.run([PYTHON, script, "--applicable", os.path.join(source, "suite", "v1")],
                                capture_output=True, text=True).stdout.strip().split(",")
        check(len(listed) == 293, f"Dex-Net: 293 cases with one mu, not {len(listed)}")
        status, text = suite_run(exactgrasp, f"{PYTHON} {script} {dn} {{contacts.txt}}", "--pairs", "--case",
                                 "circle-030a524e82267ba8,lshape-2f327f6a38ea6e23")
        check(status == 1 and "RESULT: pass 1 fail 1 tolerated 0 timeout 0 crash 0 of 2 " in text,
              "Dex-Net: pass 1 fail 1", text)
        check(re.search(r"^  extra \d+ \d+: reason not-fc:", text, re.M), "Dex-Net: a clearly non-FC pair (|n.d|)", text)
        # A case with two friction coefficients is refused by the adapter (exit 2), named.
        status, text = suite_run(exactgrasp, f"{PYTHON} {script} {dn} {{contacts.txt}}", "--pairs", "--case",
                                 "errata-E1-missed-de89af3ff3322b75")
        check("different friction coefficients" in text and "crash 1 of 1" in text, "Dex-Net: two mu refused", text)

    if not ran:
        print("SKIP: no peer checkout at its pinned commit in " + peers)
        return 77
    print(f"{ran} real peers scored, {len(failures)} failed expectations")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
