"""The frozen degenerate-case conformance suite (docs/suite.md), for Python test suites.

    import pytest, exactgrasp.suite

    @pytest.mark.parametrize("name,contacts,expected", exactgrasp.suite.cases(tags=["mu1"]))
    def test_my_planner(name, contacts, expected):
        assert sorted(map(tuple, my_planner(contacts))) == expected

cases() loads a version as `exactgrasp suite` does: the SHA-256 of its SHA256SUMS must be the
pinned digest and every file must have its sum (else InputError naming the file). The suite is
found at $EXACTGRASP_SUITE_DIR, else the installed share/exactgrasp/suite (an ancestor of this
package's directory holds share/), else the source tree the module was built from.
"""
import hashlib as _hashlib
import os as _os
from collections import namedtuple as _namedtuple

from . import InputError, read

# The digest of each frozen version: the same pins as the command line's (cli/cmd_suite.cpp;
# python/tests checks that the two agree).
DIGESTS = {"v1": "07c050ffaf3bc84d221253b04a5c5808dfec7926492fc86754f8c17c95a19e29"}

Case = _namedtuple("Case", "name contacts expected")
Case.__doc__ = """One case: its name, its Contacts (exactgrasp.read of the case's file) and the
expected FC triples (or pairs) as a sorted list of tuples of 0-based indices."""
Entry = _namedtuple("Entry", "name n triples pairs tags path")
Entry.__doc__ = """A manifest line: name, contacts, FC triple and pair counts, tags, and the case's
file stem (path + ".txt", ".triples", ".pairs", ".triples.proof", ".pairs.proof")."""


def root():
    """The directory holding the suite's versions (v1/, ...)."""
    env = _os.environ.get("EXACTGRASP_SUITE_DIR")
    if env:
        return env
    here = _os.path.dirname(_os.path.abspath(__file__))
    d = here
    for _ in range(6):
        d = _os.path.dirname(d)
        candidate = _os.path.join(d, "share", "exactgrasp", "suite")
        if _os.path.isdir(candidate):
            return candidate
    try:
        from ._source_suite import SUITE_DIR  # written into the build tree only
        return SUITE_DIR
    except ImportError:
        raise InputError("exactgrasp.suite: no suite found: set EXACTGRASP_SUITE_DIR to the directory "
                         "holding v1/ (share/exactgrasp/suite of an installed exactgrasp)") from None


def _sha256(path):
    with open(path, "rb") as f:
        return _hashlib.sha256(f.read()).hexdigest()


def entries(version="v1", tags=None):
    """The manifest of `version` after its digest and every file's sum were checked, as Entry
    tuples; with `tags`, only the cases that have every one of them."""
    if version not in DIGESTS:
        raise InputError(f"exactgrasp.suite: unknown suite version '{version}' (known: {', '.join(DIGESTS)})")
    d = _os.path.join(root(), version)
    sums = _os.path.join(d, "SHA256SUMS")
    if not _os.path.isfile(sums):
        raise InputError(f"{sums}: cannot read: no such file")
    digest = _sha256(sums)
    if digest != DIGESTS[version]:
        raise InputError(f"{sums}: its sha256 is {digest}, not the digest of suite {version} "
                         f"({DIGESTS[version]}): this is not the frozen suite {version}")
    listed = set()
    with open(sums, encoding="utf-8") as f:
        for k, line in enumerate(f, 1):
            want, rel = line.rstrip("\n").split("  ", 1)
            path = _os.path.join(d, rel)
            got = _sha256(path)
            if got != want:
                raise InputError(f"{path}: its sha256 is {got}, SHA256SUMS line {k} says {want}: "
                                 f"the file was changed (suite {version} is frozen)")
            listed.add(rel)
    for name in _os.listdir(_os.path.join(d, "cases")):
        if "cases/" + name not in listed:
            raise InputError(f"{_os.path.join(d, 'cases', name)}: a file SHA256SUMS does not list "
                             f"(suite {version} is frozen)")
    want = set(tags or [])
    out = []
    with open(_os.path.join(d, "manifest"), encoding="utf-8") as f:
        lines = f.read().splitlines()
    for line in lines[1:]:
        name, *fields = line.split(" ")
        kv = dict(x.split("=", 1) for x in fields)
        case_tags = kv["tags"].split(",")
        if want <= set(case_tags):
            out.append(Entry(name, int(kv["n"]), int(kv["triples"]), int(kv["pairs"]), case_tags,
                             _os.path.join(d, "cases", name)))
    if not out:
        raise InputError(f"exactgrasp.suite: no case of suite {version} has every tag of {sorted(want)}")
    return out


def _grasps(path):
    with open(path, encoding="utf-8") as f:
        return [tuple(int(x) for x in line.split()) for line in f if line.strip()]


def cases(version="v1", tags=None, pairs=False):
    """Every case of `version` (with `tags`: those that have every one of them) as Case(name,
    contacts, expected): expected the FC triples (pairs=True: FC pairs), sorted tuples. A list, for
    pytest.mark.parametrize("name,contacts,expected", ...)."""
    return [Case(e.name, read(e.path + ".txt"), _grasps(e.path + (".pairs" if pairs else ".triples")))
            for e in entries(version, tags)]


def ids(selected):
    """The case names of a cases() list, for parametrize(..., ids=ids(selected))."""
    return [c.name for c in selected]
