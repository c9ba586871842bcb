"""The Python module against the command line and the exact truth (ctest: python_module).

Environment: EXACTGRASP_BINARY (the CLI), EXACTGRASP_SOURCE_DIR (the repository);
PYTHONPATH must reach build/python.
"""
import contextlib
import glob
import sys
from decimal import Decimal
import io
import json
import os
import re
import subprocess
import threading
import time
from fractions import Fraction

import numpy as np
import pytest

import exactgrasp as eg

SOURCE = os.environ.get("EXACTGRASP_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
BINARY = os.environ.get("EXACTGRASP_BINARY", os.path.join(SOURCE, "build", "exactgrasp"))
CORPUS = sorted(glob.glob(os.path.join(SOURCE, "tests", "regression", "*.json")))
TINY = 2 ** -60


def cli(*args, check=True):
    r = subprocess.run([BINARY, *args], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"exactgrasp {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r


def cli_grasps(*args):
    out = cli(*args).stdout
    rows = [list(map(int, line.split())) for line in out.splitlines() if line.strip()]
    return rows


def rows(a):
    return [list(map(int, r)) for r in a.tolist()]


# ---- The regression corpus: module == CLI ---------------------------------------------------

def test_corpus_is_there():
    assert len(CORPUS) >= 40


@pytest.mark.parametrize("path", CORPUS, ids=os.path.basename)
def test_corpus_against_cli(path):
    c = eg.read(path)
    triples = eg.fc_triples(c)
    assert triples.dtype == np.int32 and triples.ndim == 2 and triples.shape[1] == 3
    assert rows(triples) == cli_grasps("enumerate", path)
    assert rows(eg.fc_pairs(c)) == cli_grasps("enumerate", "--pairs", path)
    # The corpus files' own truth (written by the fuzzer, reviewed) agrees as well.
    with open(path[: -len(".json")] + ".triples") as f:
        assert rows(triples) == [list(map(int, l.split())) for l in f if l.strip() and not l.startswith("#")]
    assert rows(eg.fc_triples(c, "brute")) == rows(triples)
    # Two threads through the command line's driver: the same array.
    assert np.array_equal(eg.fc_triples(c, threads=2), triples)
    assert np.array_equal(eg.fc_triples(c, "fast", threads=2), eg.enumerate(c, "fast"))
    # The fast engine: the same answers as the CLI's, right or wrong, at both tolerances.
    assert rows(eg.enumerate(c)) == cli_grasps("enumerate", "--engine", "fast", path)
    assert rows(eg.enumerate(c, tolerance=0)) == cli_grasps("enumerate", "--engine", "fast", "--tolerance", "0", path)
    assert rows(eg.enumerate(c, "fast", pairs=True)) == cli_grasps("enumerate", "--engine", "fast", "--pairs", path)


@pytest.mark.parametrize("path", CORPUS[::6], ids=os.path.basename)
def test_corpus_verify_and_certify_against_cli(path, tmp_path):
    c = eg.read(path)
    truth = rows(eg.fc_triples(c))
    n = len(c)
    # A planner that drops the first FC triple and adds the first non-FC one.
    allt = [[i, j, k] for i in range(n) for j in range(i + 1, n) for k in range(j + 1, n)]
    wrong = [t for t in allt if t not in truth][:1]
    theirs = truth[1:] + wrong
    listing = tmp_path / "theirs.txt"
    listing.write_text("".join(f"{a} {b} {d}\n" for a, b, d in theirs))
    r = eg.verify(c, np.array(theirs, dtype=np.int64).reshape(-1, 3))
    report = json.loads(cli("verify", "--json", path, str(listing), check=False).stdout)
    assert (r.missing, r.extra, r.agree, r.reported) == (report["missing"], report["extra"], report["agree"],
                                                         report["reported"])
    assert [(list(d.grasp), d.kind, d.key, d.reason, str(d.margin), d.details) for d in r.differences] == [
        (d["grasp"], d["kind"], d["reason"], d["text"], d["margin"], d["details"]) for d in report["differences"]]
    assert r.missing == (1 if truth else 0) and r.extra == len(wrong)
    assert r.ok == (not truth and not wrong)
    assert eg.verify(c, str(listing)).missing == r.missing  # a grasp-list file, read as the CLI reads it
    assert_same_as_cli(r, report)
    # verify's planner options, field by field against the CLI on the same list.
    for opts in ({"tolerate_margin": "1e-9", "tolerate_zero": True}, {"subset": True, "margins": True},
                 {"one_based": True, "tolerate_margin": Fraction(1, 3), "margins": True}):
        base = 1 if opts.get("one_based") else 0
        listing.write_text("".join(f"{a + base} {b + base} {d + base}\n" for a, b, d in theirs))
        res = cli("verify", "--json", *cli_flags(opts), path, str(listing), check=False)
        got = eg.verify(c, [[x + base for x in g] for g in theirs], **opts)
        assert_same_as_cli(got, json.loads(res.stdout))
        assert got.ok == (res.returncode == 0)
    listing.write_text("".join(f"{a} {b} {d}\n" for a, b, d in theirs))
    for d in r.differences:
        assert d.certificate.fc == d.missing
        assert (d.margin > 0) == d.missing
        assert eg.check(c, d.certificate).ok
    # certify: the same JSON lines as the CLI's; check: every one holds.
    certs = eg.certify(c)
    assert [x.json() for x in certs] == cli("certify", path).stdout.splitlines()
    assert [x.fc for x in certs] == [t in truth for t in allt]
    out = tmp_path / "certs.jsonl"
    out.write_text(cli("certify", path).stdout)
    rep = eg.check(c, str(out))
    assert rep.total == len(allt) and rep.held == len(allt)
    # ok as the CLI's exit status: a set of fewer than 3 contacts has no triple, and no proof.
    assert rep.ok == bool(allt) == (cli("check", path, str(out), check=False).returncode == 0)


# ---- verify's planner options against `exactgrasp verify --json` ------------------------------

def planner_list(c, arity, seed, eps=Fraction(1, 10 ** 6)):
    """A float planner's list: grasps with margin > eps, and those within eps of the boundary on
    the wrong side (tiny positive ones dropped, zero and tiny negative ones listed), plus one clear
    mistake each way and a repeated line, in a shuffled order with shuffled indices."""
    import itertools
    import random
    rnd = random.Random(seed)
    allg = list(itertools.combinations(range(len(c)), arity))
    m = {g: eg.margin(c, g).exact for g in allg}
    listed = [g for g in allg if m[g] > eps or -eps < m[g] <= 0]
    clear_fc = sorted((g for g in allg if m[g] > eps), key=lambda g: -m[g])
    clear_not = sorted((g for g in allg if m[g] < -eps), key=lambda g: m[g])
    if clear_fc:
        listed.remove(clear_fc[0])
    if clear_not:
        listed.append(clear_not[0])
    rnd.shuffle(listed)
    if listed:
        listed.insert(rnd.randrange(len(listed) + 1), listed[0])
    out = []
    for g in listed:
        g = list(g)
        rnd.shuffle(g)
        out.append(g)
    return out, m


PLANNER_OPTIONS = [
    {},
    {"tolerate_margin": "1e-9"},
    {"tolerate_margin": "1e-9", "tolerate_zero": True},
    {"tolerate_zero": True},
    {"tolerate_margin": 1e-9},  # a float: its exact binary value, not 1/10^9
    {"subset": True},
    {"subset": True, "tolerate_margin": Fraction(1, 1000), "margins": True},
    {"margins": True},
    {"margins": True, "one_based": True},
    {"one_based": True, "tolerate_margin": Fraction(1, 10 ** 6), "tolerate_zero": True, "subset": True},
    {"tolerate_margin": 0},
    {"max_explained": 1, "tolerate_margin": 1},
]


def cli_flags(opts):
    flags = []
    if "tolerate_margin" in opts:
        v = opts["tolerate_margin"]
        f = Fraction(v) if not isinstance(v, str) else None
        flags += ["--tolerate-margin", v if isinstance(v, str) else f"{f.numerator}/{f.denominator}"]
    for k, flag in (("tolerate_zero", "--tolerate-zero"), ("subset", "--subset"), ("margins", "--margins"),
                    ("one_based", "--one-based")):
        if opts.get(k):
            flags.append(flag)
    if "max_explained" in opts:
        flags += ["--max-explained", str(opts["max_explained"])]
    return flags


def assert_same_as_cli(r, j):
    """A VerifyReport against the JSON report of `exactgrasp verify --json` on the same input."""
    assert (r.missing, r.extra, r.agree, r.reported, r.duplicate_lines, r.duplicate_grasps) == (
        j["missing"], j["extra"], j["agree"], j["reported"], j["duplicate_lines"], j["duplicate_grasps"])
    assert (r.unlisted, r.tolerated_missing, r.tolerated_extra, r.subset, r.index_base) == (
        j["unlisted"], j["tolerated_missing"], j["tolerated_extra"], j["subset"], j["index_base"])
    assert r.tolerated == r.tolerated_missing + r.tolerated_extra
    assert (None if r.tolerate_margin is None else str(r.tolerate_margin)) == j["tolerance"]["margin"]
    assert r.tolerate_zero == j["tolerance"]["zero"]
    ours = []
    for d in r.differences:
        row = [d.kind, d.tolerated, list(d.grasp), d.line if d.kind == "extra" else None, d.explained]
        if d.explained:
            row += [d.key, d.reason, str(d.margin), d.details, d.conditions, [str(x) for x in d.direction]]
        ours.append(row)
    theirs = []
    for x in j["differences"]:
        row = [x["kind"], x["tolerated"], x["grasp"], x.get("line"), x["explained"]]
        if x["explained"]:
            row += [x["reason"], x["text"], x["margin"], x["details"], x["conditions"], x["direction"]]
        theirs.append(row)
    assert ours == theirs
    assert [d.label for d in r.differences] == [("tolerated-" if x["tolerated"] else "") + x["kind"]
                                                for x in j["differences"]]
    assert [(list(g), t, list(l)) for g, t, l in r.duplicates] == [
        (x["grasp"], x["times"], x["lines"]) for x in j["duplicates"]]
    for key in ("missing", "extra", "tolerated_missing", "tolerated_extra"):
        assert r.summary[key] == {e["reason"]: e["count"] for e in j["summary"][key]}
    assert r.summary["unexplained"] == j["summary"]["unexplained"]
    if "margins" in j:
        assert [(list(g), line, str(m)) for g, line, m in r.margins] == [
            (x["grasp"], x["line"], x["margin"]) for x in j["margins"]]
        assert r.ranking == j["ranking"]
        assert r.ranked == j["ranking"].startswith("descending")
    else:
        assert r.margins is None and r.ranked is None and r.ranking is None


PLANNER_SETS = [("near-a4", 3), ("near-a3", 3), ("near-anchor-plane", 3), ("near-equal-alpha", 3), ("near-a1", 3),
                ("near-a4", 2), ("near-circle", 2)]


@pytest.mark.parametrize("family, arity", PLANNER_SETS)
def test_verify_planner_options_against_cli(family, arity, tmp_path):
    c = eg.generate(family, 3, min_n=6, max_n=8).contacts
    contacts = tmp_path / "contacts.txt"
    contacts.write_text(c.text())
    listed, m = planner_list(c, arity, seed=len(family))
    seen_tolerated = False
    for opts in PLANNER_OPTIONS:
        base = 1 if opts.get("one_based") else 0
        rows_ = [[i + base for i in g] for g in listed]
        listing = tmp_path / "theirs.txt"
        listing.write_text("".join(" ".join(map(str, g)) + "\n" for g in rows_))
        args = ["verify", "--json", *(["--pairs"] if arity == 2 else []), *cli_flags(opts), str(contacts), str(listing)]
        res = cli(*args, check=False)
        assert res.returncode in (0, 1), res.stderr
        j = json.loads(res.stdout)
        r = eg.verify(c, rows_, pairs=arity == 2, **opts)
        assert_same_as_cli(r, j)
        assert r.ok == (res.returncode == 0)
        # The same list as a file, read by the command line's reader.
        assert_same_as_cli(eg.verify(c, str(listing), pairs=arity == 2, **opts), j)
        seen_tolerated |= r.tolerated > 0
        # What the options mean, beyond agreeing with the command line:
        band = opts.get("tolerate_margin")
        band = None if band is None else Fraction(band)
        for d in r.differences:
            if not d.explained:
                continue
            assert d.tolerated == ((band is not None and 0 < abs(d.margin) <= band)
                                   or (opts.get("tolerate_zero", False) and d.margin == 0))
            assert eg.check(c, d.certificate).ok and (d.certificate.fc == d.missing)
        if opts.get("subset"):
            assert r.missing == 0 and not any(d.kind == "missing" for d in r.differences)
            assert r.unlisted == sum(1 for g, x in m.items() if x > 0) - r.agree
        if opts.get("margins"):
            assert [x for _, _, x in r.margins] == [m[tuple(sorted(i - base for i in g))] for g in rows_]
        if opts.get("one_based"):
            assert all(min(d.grasp) >= 1 for d in r.differences)
            assert all(min(d.certificate.grasp) >= 0 for d in r.differences if d.explained)
    if family in ("near-a4", "near-a3", "near-anchor-plane"):
        assert seen_tolerated, "the planner's near-boundary mistakes should have been tolerated"


def test_verify_float_tolerance_is_its_binary_value():
    c = eg.generate("near-a4", 3, min_n=6, max_n=8).contacts
    listed, _ = planner_list(c, 3, seed=1)
    r = eg.verify(c, listed, tolerate_margin=1e-9)
    assert r.tolerate_margin == Fraction(1e-9) != Fraction(1, 10 ** 9)
    assert eg.verify(c, listed, tolerate_margin="1e-9").tolerate_margin == Fraction(1, 10 ** 9)
    assert eg.verify(c, listed, tolerate_margin="1/1000000000").tolerate_margin == Fraction(1, 10 ** 9)
    assert eg.verify(c, listed, tolerate_margin=Fraction(3, 7)).tolerate_margin == Fraction(3, 7)
    assert eg.verify(c, listed, tolerate_margin=0).tolerate_margin == 0


def test_verify_tolerance_band_exactly_on_its_boundary():
    """A difference of margin m is tolerated for EPS = |m| exactly and above, not for EPS just below;
    margin 0 only with tolerate_zero."""
    c = eg.generate("near-a4", 3, min_n=6, max_n=8).contacts
    listed, m = planner_list(c, 3, seed=1)
    r = eg.verify(c, listed)
    small = [d for d in r.differences if d.margin != 0 and abs(d.margin) < Fraction(1, 10 ** 6)]
    zero = [d for d in r.differences if d.margin == 0]
    assert small and zero
    for d in small:
        eps = abs(d.margin)
        for band, tolerated in ((eps, True), (eps * (1 - Fraction(1, 2 ** 60)), False),
                                (eps * (1 + Fraction(1, 2 ** 60)), True)):
            got = {tuple(x.grasp): x.tolerated for x in eg.verify(c, listed, tolerate_margin=band).differences}
            assert got[tuple(d.grasp)] == tolerated, (d, band)
    big = eg.verify(c, listed, tolerate_margin=1)
    assert not any(x.tolerated for x in big.differences if x.margin == 0)
    assert all(x.tolerated for x in eg.verify(c, listed, tolerate_zero=True).differences if x.margin == 0)
    assert not any(x.tolerated for x in eg.verify(c, listed, tolerate_zero=True).differences if x.margin != 0)


def test_verify_margins_ranked_best_first_against_cli(tmp_path):
    """A top-k list sorted by exact margin, best first, is `ranked`; one swapped pair is not."""
    c = eg.generate("near-a3", 3, min_n=6, max_n=8).contacts
    contacts = tmp_path / "c.txt"
    contacts.write_text(c.text())
    _, m = planner_list(c, 3, seed=2)
    best = sorted((g for g in m if m[g] > 0), key=lambda g: -m[g])[:5]
    assert len(best) == 5 and m[best[0]] > m[best[1]]
    for listed, ranked in ((best, True), ([best[1], best[0]] + best[2:], False)):
        listing = tmp_path / "top.txt"
        listing.write_text("".join(" ".join(map(str, g)) + "\n" for g in listed))
        res = cli("verify", "--json", "--subset", "--margins", str(contacts), str(listing))
        j = json.loads(res.stdout)
        r = eg.verify(c, listed, subset=True, margins=True)
        assert_same_as_cli(r, j)
        assert r.ok and r.ranked == ranked and r.unlisted == sum(1 for x in m.values() if x > 0) - 5
        assert [x for _, _, x in r.margins] == [m[g] for g in listed]


def test_verify_option_errors_are_the_cli_messages(tmp_path):
    c = eg.generate("near-a4", 3, min_n=6, max_n=8).contacts
    contacts = tmp_path / "c.txt"
    contacts.write_text(c.text())
    listing = tmp_path / "g.txt"
    listing.write_text("1 2 3\n0 1 2\n")
    r = cli("verify", "--one-based", str(contacts), str(listing), check=False)
    assert r.returncode == 2
    want = r.stderr.split(": ", 1)[1].strip().replace(str(listing), "<reported>")
    with pytest.raises(ValueError) as e:
        eg.verify(c, [[1, 2, 3], [0, 1, 2]], one_based=True)
    assert str(e.value) == want
    with pytest.raises(ValueError) as e:
        eg.verify(c, str(listing), one_based=True)
    assert str(e.value) == r.stderr.split(": ", 1)[1].strip()
    r = cli("verify", "--tolerate-margin", "-1/2", str(contacts), str(listing), check=False)
    assert r.returncode == 2 and "needs EPS >= 0 (a bound on |margin|), got '-1/2'" in r.stderr
    with pytest.raises(ValueError, match=re.escape("tolerate_margin needs EPS >= 0 (a bound on |margin|), got '-1/2'")):
        eg.verify(c, [[0, 1, 2]], tolerate_margin=Fraction(-1, 2))
    with pytest.raises(ValueError, match="tolerate_margin"):
        eg.verify(c, [[0, 1, 2]], tolerate_margin="one")
    with pytest.raises(ValueError, match="not a finite number"):
        eg.verify(c, [[0, 1, 2]], tolerate_margin=float("inf"))
    with pytest.raises(ValueError, match="grasp-list file"):
        eg.verify(c, [[0, 1, 2]], header=True)


def test_verify_csv_options_against_cli(tmp_path):
    c = eg.generate("near-a3", 3, min_n=6, max_n=8).contacts
    contacts = tmp_path / "c.txt"
    contacts.write_text(c.text())
    listed, _ = planner_list(c, 3, seed=4)
    csv = tmp_path / "theirs.csv"
    csv.write_text("score,i,j,k\n" + "".join(f"0.5,{a + 1},{b + 1},{d + 1}\n" for a, b, d in listed))
    res = cli("verify", "--json", "--header", "--columns", "i,j,k", "--one-based", "--margins", "--tolerate-margin",
              "1e-9", str(contacts), str(csv), check=False)
    j = json.loads(res.stdout)
    r = eg.verify(c, csv, header=True, columns="i,j,k", one_based=True, margins=True, tolerate_margin="1e-9")
    assert_same_as_cli(r, j)
    assert_same_as_cli(eg.verify(c, csv, header=True, columns=[2, 3, 4], one_based=True, margins=True,
                                 tolerate_margin="1e-9"), j)


# ---- Input: exact values, the same errors as the CLI ------------------------------------------

BAD_FILES = {
    "zero-normal.txt": "0 0 0 0 1\n",
    "negative-mu.txt": "0 0 1 0 1\n1 0 -1 0 -1/2\n",
    "not-a-number.txt": "0 0 1 0 1\n1 zero -1 0 1\n",
    "too-few.txt": "0 0 1 0\n",
    "bad.json": '{"contacts": [{"p": [0, 0], "n": [1, 0]}]}',
    "garbage.json": '{"contacts": [',
}


@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_read_errors_are_the_cli_messages(name, tmp_path):
    path = tmp_path / name
    path.write_text(BAD_FILES[name])
    r = cli("enumerate", str(path), check=False)
    assert r.returncode == 2
    prefix = "exactgrasp enumerate: "
    assert r.stderr.startswith(prefix)
    with pytest.raises(ValueError) as e:
        eg.read(path)
    assert isinstance(e.value, eg.InputError)
    assert str(e.value) == r.stderr[len(prefix):].rstrip("\n")


@pytest.mark.parametrize("engine", ["fast", "double-brute"])
@pytest.mark.parametrize("x", ["1e400", "1e-400"])
def test_double_engines_refuse_what_a_double_cannot_hold_as_the_cli(engine, x, tmp_path):
    path = tmp_path / "huge.txt"
    path.write_text(f"0 0 1 0 1\n{x} 0 -1 0 1\n0 1 0 -1 1\n")
    r = cli("enumerate", "--engine", engine, str(path), check=False)
    assert r.returncode == 2
    want = r.stderr[len("exactgrasp enumerate: "):].rstrip("\n")
    assert "for the double engines" in want
    c = eg.read(path)
    for call in (lambda: eg.enumerate(c, engine), lambda: eg.fc_triples(c, engine, threads=2),
                 lambda: eg.fc_pairs(c, engine), lambda: eg.enumerate(c, engine, pairs=True, tolerance=0),
                 lambda: eg.fc_triples(c, engine, callback=lambda i, j, k: None)):
        with pytest.raises(ValueError) as e:
            call()
        assert str(e.value) == want
    assert len(eg.fc_triples(c)) == len(cli_grasps("enumerate", str(path)))  # exact: no limit
    assert rows(eg.fc_pairs(c, "brute")) == cli_grasps("enumerate", "--pairs", str(path))


# A frictionless contact at (x, 0) with normal (0, 1): its wrench is (0, 1, x), x exactly the torque.
@pytest.mark.parametrize("x, refused", [(2 ** 340, False), (2 ** 340 + Fraction(TINY), True),
                                        (2 ** 340 - Fraction(TINY), False)])
def test_double_range_exactly_on_its_boundary(x, refused):
    c = eg.contacts([[0, 0], [x, 0], [0, 1]], [[1, 0], [0, 1], [0, -1]], [1, 0, 1])
    for engine in ("fast", "double-brute"):
        for call in (lambda: eg.enumerate(c, engine), lambda: eg.fc_pairs(c, engine)):
            if refused:
                with pytest.raises(eg.InputError, match=r"contacts\[1\]: contact 1: .* too large for the double"):
                    call()
            else:
                call()


def test_grasp_indices_are_integers_only():
    c = eg.contacts([[0, 0], [1, 0], [0, 1]], [[1, 0], [-1, 0], [0, -1]], 1)
    assert eg.is_force_closure(c, [0, 1, 2])
    for bad, what in (([0.9, 1, 2], "float 0.9"), ([0, 1.0, 2], "float 1.0"), ([0, 1, True], "bool True"),
                      (np.array([0.0, 1.0, 2.0]), "float 0.0"), ([Fraction(0), 1, 2], "Fraction"),
                      (np.array([False, True]), "bool False"), (["0", 1, 2], "str '0'")):
        k = next(i for i, v in enumerate(np.asarray(bad, dtype=object).tolist())
                 if isinstance(v, bool) or not isinstance(v, int)) + 1
        for call in (eg.is_force_closure, eg.margin, eg.certify):
            with pytest.raises(TypeError, match=re.escape(f"grasp: index {k}: a contact index is an integer, got {what}")):
                call(c, bad)
    with pytest.raises(TypeError, match=re.escape("grasps[1]: index 3: a contact index is an integer, got float 2.5")):
        eg.certify(c, [[0, 1, 2], [0, 1, 2.5]])
    # Integers of every kind are indices: the same answer.
    for good in ([0, 1, 2], (2, 0, 1), np.array([0, 1, 2], dtype=np.uint8), [np.int64(0), np.int32(1), 2]):
        assert eg.is_force_closure(c, good) and eg.certify(c, good).grasp == (0, 1, 2)
        assert eg.margin(c, good).exact == eg.margin(c, [0, 1, 2]).exact


def test_repeated_ids_are_the_readers_error(tmp_path):
    path = tmp_path / "ids.txt"
    path.write_text("x y nx ny mu id\n0 0 1 0 1 a\n1 0 -1 0 1 a\n")
    r = cli("enumerate", str(path), check=False)
    assert r.returncode == 2
    reason = r.stderr.rstrip("\n").split(":3:1: id: ", 1)[1]
    assert reason == "the id 'a' is already the id of contact 0: ids name contacts and must be unique"
    with pytest.raises(eg.InputError) as e:
        eg.contacts([[0, 0], [1, 0]], [[1, 0], [-1, 0]], 1, ids=["a", "a"])
    assert str(e.value) == "<python>: contacts[1].id: " + reason
    with pytest.raises(eg.InputError, match=r"contacts\[1\]\.id: the id '7' is already"):
        eg.contacts([[0, 0], [1, 0]], [[1, 0], [-1, 0]], 1, ids=[7, "7"])
    with pytest.raises(eg.InputError, match=r"<python>: ids: one id per contact: 2 contacts, 1 ids"):
        eg.contacts([[0, 0], [1, 0]], [[1, 0], [-1, 0]], 1, ids=["a"])
    with pytest.raises(eg.InputError, match=r"2 contacts, 3 ids"):
        eg.contacts([[0, 0], [1, 0]], [[1, 0], [-1, 0]], 1, ids=["a", "b", "c"])
    assert eg.contacts([[0, 0], [1, 0]], [[1, 0], [-1, 0]], 1, ids=["a", "b"]).ids() == ["a", "b"]
    assert eg.contacts([[0, 0], [1, 0]], [[1, 0], [-1, 0]], 1, ids=["", ""]).ids() == ["", ""]  # no id twice


def test_check_of_no_certificates_proves_nothing_as_the_cli(tmp_path):
    c = antipodal(Fraction(0))
    empty = tmp_path / "none.jsonl"
    empty.write_text("")
    contacts = tmp_path / "c.txt"
    contacts.write_text(c.text())
    r = cli("check", str(contacts), str(empty), check=False)
    assert r.returncode == 1
    said = r.stdout.splitlines()[-2]  # the last line says what the verdict is about
    assert said == "no certificates: nothing is proved"
    for certificates in ([], (), str(empty)):
        rep = eg.check(c, certificates)
        assert not rep.ok and not rep and rep.total == 0 and rep.failures == []
        assert rep.message == said and said in repr(rep)
    one = eg.check(c, eg.certify(c, [0, 1]))
    assert one.ok and one.total == 1 and one.message is None


# An integer of d digits without str(int) (limited to 4300 digits by default): exact arithmetic.
def digits(d):
    return 10 ** (d - 1) + 7


@pytest.mark.parametrize("text, value", [
    ("1e100000", 10 ** 100000), ("1e-100000", Fraction(1, 10 ** 100000)), ("-25e-100000", Fraction(-25, 10 ** 100000)),
    ("1e100001", None), ("1e-100001", None), ("0e999999", None), ("1e100000000", None), ("-1E+100000000", None),
], ids=lambda v: v if isinstance(v, str) else "")
def test_decimal_exponent_is_the_readers_limit(text, value, tmp_path):
    """A Decimal is read as its digits and exponent by the file grammar: the exponent limit of a
    file (+-100000, whatever the mantissa), refused before any power of ten is computed."""
    t0 = time.perf_counter()
    if value is None:
        path = tmp_path / "c.txt"
        path.write_text(f"{text} 0 1 0 1\n")
        r = cli("enumerate", str(path), check=False)
        assert r.returncode == 2
        reason = r.stderr.rstrip("\n").split("field 1 (x): ", 1)[1]
        with pytest.raises(eg.InputError) as e:
            eg.contacts([[Decimal(text), 0]], [[1, 0]], 1)
        assert str(e.value).startswith("<python>: contacts[0].p[0]: expected a number")
        assert "whose exponent is beyond +-100000" in str(e.value) and "whose exponent is beyond +-100000" in reason
    else:
        assert eg.contacts([[Decimal(text), 0]], [[1, 0]], 1).exact()[0][0] == value
    assert time.perf_counter() - t0 < 5


@pytest.mark.parametrize("length, ok", [(100000, True), (100001, False)])
def test_long_numbers_are_the_readers_limit(length, ok):
    """100,000 characters at most, as in a file: an int, a negative one, a Decimal and a Fraction
    of that many characters' text alike."""
    for v in (digits(length), -digits(length - 1), Decimal(digits(length)), Fraction(1, digits(length - 2))):
        if ok:
            assert eg.contacts([[v, 0]], [[1, 0]], 1).exact()[0][0] == Fraction(v)
        else:
            with pytest.raises(eg.InputError, match=r"contacts\[0\]\.p\[0\]: expected a number.*100000"):
                eg.contacts([[v, 0]], [[1, 0]], 1)
    with pytest.raises(eg.InputError, match=r"more than 100000 digits"):
        eg.contacts([[10 ** 200000, 0]], [[1, 0]], 1)


def test_a_5000_digit_number_is_exact_both_ways():
    """Python converts between int and decimal text only up to int_max_str_digits (4300 by
    default); a valid 5,000-digit number crosses in both directions, exactly."""
    big = digits(5000)
    assert eg.parse("1" + "0" * 4998 + "7 0 1 0 1\n").exact()[0][0] == big  # text in, Fraction out
    third = Fraction(1, 3 ** 10000)  # a 4,772-digit denominator
    c = eg.contacts([[big, third], [0, 1]], [[1, 0], [-1, 0]], [Fraction(big, 3), 1])  # ints and Fractions in
    x, y, lx, ly, rx, ry = c.exact()[0]
    assert (x, y) == (big, third)
    assert {(lx, ly), (rx, ry)} == {(1, Fraction(big, 3)), (1, -Fraction(big, 3))}
    assert eg.parse(c.text()).exact() == c.exact()
    m = eg.margin(c, [0, 1])
    assert isinstance(m.exact, Fraction) and m.exact == eg.margin(eg.parse(c.text()), [0, 1]).exact


@pytest.mark.parametrize("tolerance", [float("nan"), float("inf"), -float("inf"), -1, -1.0, "-1e-9",
                                       -Fraction(TINY), np.float64("nan"), "inf", "nan"])
def test_tolerance_nan_inf_negative_are_errors(tolerance):
    c = eg.read(CORPUS[0])
    for call in (lambda: eg.enumerate(c, "fast", tolerance=tolerance),
                 lambda: eg.fc_triples(c, "double-brute", tolerance=tolerance),
                 lambda: eg.fc_pairs(c, "fast", tolerance=tolerance)):
        with pytest.raises(eg.InputError, match=r"^<python>: tolerance: "):
            call()


@pytest.mark.parametrize("tolerance", [0, -0.0, Fraction(TINY), "1e-12", 1e-9, "1e400", 10 ** 400, Decimal("1e-3")])
def test_tolerance_is_read_as_the_cli_reads_it(tolerance):
    """The CLI's --tolerance: any number >= 0 of the grammar (so 0 exactly and 2^-60 above it,
    not 2^-60 below), then its nearest double; nan and inf are not numbers."""
    path = next(p for p in CORPUS if os.path.basename(p).startswith("generic-7751"))
    c = eg.read(path)
    t = tolerance if isinstance(tolerance, str) else eg._text(tolerance, "tolerance")
    for engine in ("fast", "double-brute"):
        assert rows(eg.enumerate(c, engine, tolerance=tolerance)) == \
            cli_grasps("enumerate", "--engine", engine, "--tolerance", t, path)
        assert rows(eg.enumerate(c, engine, pairs=True, tolerance=tolerance)) == \
            cli_grasps("enumerate", "--engine", engine, "--pairs", "--tolerance", t, path)


def test_missing_file_is_the_cli_message(tmp_path):
    path = str(tmp_path / "nowhere.json")
    r = cli("enumerate", path, check=False)
    with pytest.raises(ValueError, match=re.escape(r.stderr.split(": ", 1)[1].strip())):
        eg.read(path)


def test_exact_input_routes_agree():
    pos = [[0, 0], [1, 0], ["1/2", 1]]
    nor = [[1, 0], [-1, 0], [0, -1]]
    by_text = eg.contacts(pos, nor, ["1/10", "0.1", ".1"])
    by_fraction = eg.contacts([[Fraction(x) for x in p] for p in pos], nor, [Fraction(1, 10)] * 3)
    assert by_text.exact() == by_fraction.exact()
    # A float is its exact binary value, not the decimal it prints as.
    by_float = eg.contacts(pos, nor, 0.1)
    assert by_float.exact()[0][3] == Fraction(0.1) != Fraction(1, 10)
    # numpy arrays: floats at binary value, ints exact; edges as (n, 2, 2).
    arr = eg.contacts(np.array([[0.5, 0.0], [1.0, 0.25]]), np.array([[1, 0], [-1, 0]]), np.array([0.5, 0.5]))
    assert arr.exact()[1][:2] == (Fraction(1), Fraction(1, 4))
    ed = eg.contacts([[0, 0]], edges=np.array([[[1, 1], [1, -1]]]))
    assert ed.exact()[0][2:] == (1, 1, 1, -1)
    np.testing.assert_array_equal(ed.edges(), np.array([[[1.0, 1.0], [1.0, -1.0]]]))
    np.testing.assert_array_equal(arr.positions(), np.array([[0.5, 0.0], [1.0, 0.25]]))
    # The plain text reads back to the same exact set, through the CLI's reader.
    assert eg.parse(by_text.text()).exact() == by_text.exact()


def test_bad_input_raises_value_error_naming_the_field():
    with pytest.raises(ValueError, match=r"contacts\[1\]\.mu: the friction coefficient mu must be >= 0"):
        eg.contacts([[0, 0], [1, 0]], [[1, 0], [-1, 0]], [1, "-1/2"])
    with pytest.raises(ValueError, match=r"contacts\[0\]\.n: the normal \(nx, ny\) is the zero vector"):
        eg.contacts([[0, 0]], [[0, 0]], 1)
    with pytest.raises(ValueError, match=r"contacts\[0\]\.p\[1\].*denominator is zero"):
        eg.contacts([[0, "1/0"]], [[1, 0]], 1)
    with pytest.raises(ValueError, match="not a finite number"):
        eg.contacts([[0, float("nan")]], [[1, 0]], 1)
    with pytest.raises(ValueError, match=r"shape \(n, 2\)"):
        eg.contacts([[0, 0, 0]], [[1, 0]], 1)
    c = eg.contacts([[0, 0], [1, 0]], [[1, 0], [-1, 0]], 1)
    with pytest.raises(ValueError, match="out of range"):
        eg.is_force_closure(c, [0, 2])
    with pytest.raises(ValueError, match="out of range"):
        eg.margin(c, [-1, 0])
    with pytest.raises(ValueError, match="repeated"):
        eg.certify(c, [1, 1])
    with pytest.raises(ValueError, match="unknown engine 'exakt'"):
        eg.fc_triples(c, "exakt")
    with pytest.raises(ValueError, match="threads: expected an integer from 1 to 1024, got 0"):
        eg.fc_triples(c, threads=0)
    with pytest.raises(TypeError):
        eg.fc_triples(c, threads=1.5)
    with pytest.raises(ValueError, match="tolerance applies to the floating-point engines only"):
        eg.fc_triples(c, "exact", tolerance=0)
    with pytest.raises(ValueError, match="unknown family"):
        eg.generate("no-such-family", 1)
    with pytest.raises(ValueError, match=r"<reported>:2:3: index 2: contact index 5 is out of range"):
        eg.verify(c, [[0, 1], [0, 5]], pairs=True)


# ---- Predicates exactly on their boundary and 2^-60 off it ------------------------------------

def antipodal(dy):
    """Two opposed contacts with mu = 1/2: FC iff |dy| < 1/2 (the segment strictly inside both cones)."""
    return eg.contacts([[0, 0], [1, Fraction(1, 2) + dy]], [[1, 0], [-1, 0]], Fraction(1, 2))


@pytest.mark.parametrize("dy, fc, sign", [(-TINY, True, 1), (0, False, 0), (TINY, False, -1)])
def test_pair_on_and_off_the_boundary(dy, fc, sign):
    c = antipodal(Fraction(dy))
    assert eg.is_force_closure(c, [0, 1]) == fc
    m = eg.margin(c, [0, 1])
    assert isinstance(m.exact, Fraction)
    assert (m.exact > 0) - (m.exact < 0) == sign
    assert rows(eg.fc_pairs(c)) == ([[0, 1]] if fc else [])
    cert = eg.certify(c, [0, 1])
    assert cert.fc == fc and eg.check(c, cert).ok
    # The exact margin sees 2^-60; its float is only a rendering.
    assert float(m) == m.value == float(m.exact)


def test_tampered_certificate_fails_the_checker():
    c = antipodal(Fraction(0))
    good = eg.certify(c, [0, 1])
    assert not good.fc and eg.check(c, good).ok
    lines = good.json()
    data = json.loads(lines)
    data["normal"] = ["1", "0", "0"]  # not a separating normal for these wrenches
    with open(os.path.join(os.environ.get("TMPDIR", "/tmp"), f"eg-tamper-{os.getpid()}.jsonl"), "w") as f:
        f.write(json.dumps(data) + "\n")
        name = f.name
    try:
        rep = eg.check(c, name, pairs=True)
        assert not rep.ok and rep.total == 1 and rep.failures[0][0] == (0, 1)
        # The claim is the user's, as on the command line: a file proves triples unless pairs=True.
        with pytest.raises(eg.InputError, match="a grasp of 2 contact"):
            eg.check(c, name)
    finally:
        os.unlink(name)


# ---- Generators, callbacks, the GIL ------------------------------------------------------------

def test_generate_is_deterministic_and_engines_agree():
    names = eg.families()
    assert "a1" in names and any(n.startswith("near-") for n in names)
    for name in names[:: max(1, len(names) // 12)]:
        g1, g2 = eg.generate(name, 11), eg.generate(name, 11)
        assert g1.family == name and g1.contacts.text() == g2.contacts.text()
        assert rows(eg.fc_triples(g1)) == rows(eg.fc_triples(g1, "brute"))
    assert eg.generate("a1", 1).contacts.text() != eg.generate("a1", 2).contacts.text()


def test_callbacks_see_every_grasp():
    g = eg.generate("generic", 5, min_n=8, max_n=8)
    seen = []
    assert eg.fc_triples(g, callback=lambda i, j, k: seen.append([i, j, k])) is None
    assert seen == rows(eg.fc_triples(g))
    pairs = []
    eg.fc_pairs(g, callback=lambda j, k: pairs.append([j, k]))
    assert pairs == rows(eg.fc_pairs(g))


def polygon(n, sides=16, mu="1/10"):
    """n contacts on a regular polygon's edges (float coordinates: exact binary values)."""
    t = np.linspace(0, sides, n, endpoint=False)
    e = np.floor(t)
    f = t - e
    a0, a1 = 2 * np.pi * e / sides, 2 * np.pi * (e + 1) / sides
    p = np.stack([(1 - f) * np.cos(a0) + f * np.cos(a1), (1 - f) * np.sin(a0) + f * np.sin(a1)], axis=1)
    mid = (a0 + a1) / 2
    return eg.contacts(p, -np.stack([np.cos(mid), np.sin(mid)], axis=1), mu)


def test_the_gil_is_released_during_enumeration():
    c = polygon(500)
    counter = [0]
    done = threading.Event()

    def spin():
        while not done.is_set():
            counter[0] += 1

    t0 = time.perf_counter()
    eg.fc_triples(c)
    alone = time.perf_counter() - t0
    spinner = threading.Thread(target=spin)
    spinner.start()
    time.sleep(0.05)
    before = counter[0]
    t0 = time.perf_counter()
    eg.fc_triples(c)
    during = counter[0] - before
    took = time.perf_counter() - t0
    rate_t0, rate_c0 = time.perf_counter(), counter[0]
    time.sleep(0.2)
    rate = (counter[0] - rate_c0) / (time.perf_counter() - rate_t0)
    done.set()
    spinner.join()
    assert alone > 0.02, "the set is too small to tell"
    # Holding the GIL, the spinner would run for at most one switch interval (5 ms) of `took`.
    assert during > 0.1 * rate * took, (during, rate, took)


# ---- The documentation's example ----------------------------------------------------------------

def test_readme_python_one_liner_prints_what_it_says():
    """README.md's one-liner, run as written (from the repository, with this build's module): it
    prints the non-empty list of FC triples the comment under it states, box5's golden triples."""
    with open(os.path.join(SOURCE, "README.md")) as f:
        readme = f.read()
    found = re.findall(r'^PYTHONPATH=build/python /usr/bin/python3 -c "(.*)"\n# (\[.*?\]):', readme, re.M)
    assert len(found) == 1, "README.md has one Python one-liner followed by its output"
    code, stated = found[0]
    r = subprocess.run([sys.executable, "-c", code], cwd=SOURCE, capture_output=True, text=True,
                       env={**os.environ, "PYTHONPATH": os.environ.get("PYTHONPATH", os.path.join(SOURCE, "build", "python"))})
    assert r.returncode == 0, r.stderr
    assert r.stdout == stated + "\n"
    with open(os.path.join(SOURCE, "tests", "data", "golden", "box5.triples")) as f:
        golden = [list(map(int, line.split())) for line in f if line.strip()]
    assert golden and json.loads(stated) == golden

def test_docs_python_example_runs(tmp_path, monkeypatch):
    with open(os.path.join(SOURCE, "docs", "python.md")) as f:
        doc = f.read()
    blocks = re.findall(r"```python\n(.*?)```\n\nIt prints:\n\n```text\n(.*?)```", doc, re.S)
    assert blocks, "docs/python.md has no python block followed by its output"
    monkeypatch.chdir(tmp_path)
    for code, expected in blocks:
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(code, "docs/python.md", "exec"), {"__name__": "__docs__"})
        assert out.getvalue() == expected


# ---- Everything said about one grasp agrees (issue 26.0) --------------------------------------

@pytest.mark.parametrize("family", [f for f in eg.families() if not f.startswith("near-")] + ["near-line-of-action"])
def test_margin_verdict_certificate_agree_on_every_family(family):
    # margin > 0 iff FC (the exact engine's triples and pairs) iff is_force_closure iff the
    # certificate says FC, and the checker accepts every certificate; for every triple and pair.
    for seed in (1, 2):
        c = eg.generate(family, seed, min_n=3, max_n=6).contacts
        n = len(c)
        triples = {tuple(int(x) for x in t) for t in eg.fc_triples(c)}
        pairs = {tuple(int(x) for x in p) for p in eg.fc_pairs(c)}
        grasps = [(i, j) for i in range(n) for j in range(i + 1, n)]
        grasps += [(i, j, k) for i in range(n) for j in range(i + 1, n) for k in range(j + 1, n)]
        for g in grasps:
            want = g in (pairs if len(g) == 2 else triples)
            assert (eg.margin(c, list(g)).exact > 0) == want, (family, seed, g)
            assert eg.is_force_closure(c, list(g)) == want, (family, seed, g)
            cert = eg.certify(c, list(g))
            assert cert.fc == want, (family, seed, g)
            assert eg.check(c, cert).ok, (family, seed, g)


def test_margin_rank_deficient_line_of_action_is_zero():
    # Two frictionless contacts facing each other on the line through (-12, -6) along (3, 1):
    # not FC, margin exactly 0 (it was 1/60, "force closure", before issue 26's fix).
    c = eg.contacts([[-12, -6], [-9, -5], [-12, -6], [-3, -3]],
                            [[-9, -3], [-9, -3], [6, 2], [6, 2]], [0, 0, 0, 0])
    for g in ([0, 2], [0, 3], [1, 2], [1, 3], [0, 1, 2]):
        assert eg.margin(c, g).exact == 0
        assert not eg.is_force_closure(c, g)


# ---- quality (docs/quality.md) ----

def _pair(y=0):
    # the antipodal pair of tests/test_quality.cpp: FC iff |y| < 1
    return eg.contacts([[0, 0], [2, y]], [[1, 0], [-1, 0]], [Fraction(1, 2), Fraction(1, 2)])


def test_quality_exact_fraction_and_interval():
    q = eg.quality(_pair(), [0, 1], center=(1, 0))
    assert q.fc and q.exact == Fraction(1, 3) and q.eps2 == Fraction(1, 9)
    assert isinstance(q.exact, Fraction) and abs(q.value - 1 / 3) < 1e-15
    # unit edges: eps = 2 / (3 sqrt 5), algebraic: a certified interval of width 10^-30
    a = eg.quality(_pair(), [0, 1], center=(1, 0), normalise="edge", digits=30)
    lo, hi = a.exact
    assert a.eps2 is None and hi - lo == Fraction(1, 10 ** 30)
    assert lo * lo <= Fraction(4, 45) < hi * hi
    # Dex-Net's torque_scaling S is torque_scale 1/S
    assert eg.quality(_pair(), [0, 1], torque_scaling=2).exact == eg.quality(_pair(), [0, 1], torque_scale=Fraction(1, 2)).exact


def test_quality_boundary_and_fc():
    d = Fraction(1, 2 ** 60)
    for metric in ("L1", "Linf"):
        assert eg.quality(_pair(1), [0, 1], metric).exact == 0
        assert not eg.quality(_pair(1), [0, 1], metric).fc
        assert eg.quality(_pair(1 - d), [0, 1], metric).fc
        assert eg.quality(_pair(1 + d), [0, 1], metric).exact == 0


def test_quality_agrees_with_the_cli_and_is_fc_on_families():
    for family in eg.families()[:12]:
        c = eg.generate(family, 3, min_n=3, max_n=5).contacts
        for g in ([0, 1, 2],):
            q = eg.quality(c, g, "Linf", normalise="none")
            assert q.fc == eg.is_force_closure(c, g), (family, g)
    p = os.path.join(SOURCE, "tests", "data", "cli", "box5.txt")
    out = json.loads(cli("quality", "--json", "--metric", "Linf", "--center", "1/2", "0", p, "0", "1", "2").stdout)
    q = eg.quality(eg.read(p), [0, 1, 2], "Linf", center=(Fraction(1, 2), 0))
    assert Fraction(out["lower"]) == q.lower and Fraction(out["upper"]) == q.upper
    assert Fraction(out["eps2"]) == q.eps2


def test_quality_bad_arguments():
    with pytest.raises(ValueError):
        eg.quality(_pair(), [0, 1], "L2")
    with pytest.raises(ValueError):
        eg.quality(_pair(), [0, 1], torque_scale=0)
    with pytest.raises(ValueError):
        eg.quality(_pair(), [0, 1], normalise="unit")
    with pytest.raises(TypeError):
        eg.quality(_pair(), [0, 1], center=(True, 0))


def test_quality_certificates_equal_the_cli_and_check_exactly(tmp_path):
    p = os.path.join(SOURCE, "tests", "data", "cli", "box5.txt")
    c = eg.read(p)
    for metric, e2 in (("L1", Fraction(1, 14)), ("Linf", Fraction(4, 21))):
        opts = ("--quality", metric, "--center", "0", "0", "--torque-scaling", "1")
        text = eg.certify_quality(c, None, metric, center=(0, 0), torque_scaling=1)
        assert text == cli("certify", *opts, p).stdout  # byte for byte
        path = tmp_path / "q.txt"
        path.write_text(text)
        line = text.splitlines()[1]
        assert line.startswith("e 0 1 2 " + str(e2) + " ")
        one = text.splitlines()[0] + "\n" + line + "\n"
        assert eg.check_quality(c, one, metric, claim_eps2=e2).ok
        assert eg.check_quality(c, one, metric, at_least_eps2=e2 * (1 - Fraction(TINY))).ok
        r = eg.check_quality(c, one, metric, at_least_eps2=e2 * (1 + Fraction(TINY)))
        assert not r.ok and r.failed == 1 and "less than the claimed" in r.failures[0][1]
        assert not eg.check_quality(c, one, metric, at_most_eps2=e2 * (1 - Fraction(TINY))).ok
        # the whole file, as exactgrasp check --quality: the same counts and about line
        r = eg.check_quality(c, str(path), metric, at_least_eps2=Fraction(1, 1000))
        out = cli("check", "--quality", metric, "--at-least-eps2", "1/1000", p, str(path), check=False)
        assert out.returncode == 1 and not r.ok
        assert f"certificates {r.total} hold {r.held} fail {r.failed}" in out.stdout
        assert out.stdout.splitlines()[-1] == "about " + r.about
        # other parameters than the certificates': refused
        other = "Linf" if metric == "L1" else "L1"
        assert eg.check_quality(c, text, other, at_least_eps2=0).refused
        assert eg.check_quality(c, text, metric, center=(1, 0), at_least_eps2=0).refused
    with pytest.raises(ValueError):
        eg.check_quality(c, text, "L1", claim_eps2=0, at_most_eps2=0)
    with pytest.raises(ValueError):
        eg.check_quality(c, text, "L1")
    # irrational wrenches: an InputError naming the contact
    s = eg.parse("0 0 1 0 1/2\n2 0 -1 -1 1/2\n1 2 0 -1 1/2\n")
    with pytest.raises(eg.InputError, match="contact 1"):
        eg.certify_quality(s, [(0, 1, 2)])
    assert eg.certify_quality(s, [(0, 1, 2)], normalise="none").startswith("q 3 3 L1 0 0 1 none\n")


def test_fc_triples_min_quality_and_top_equal_the_cli():
    p = os.path.join(SOURCE, "tests", "data", "cli", "box5.txt")
    c = eg.read(p)
    # about (2, 1): {0,1,2} has eps 1/2 exactly, the other three sqrt(1/6): ties in lexicographic order
    assert rows(eg.fc_triples(c, top=3, center=(2, 1))) == [[0, 1, 2], [0, 3, 4], [1, 3, 4]]
    assert rows(eg.fc_triples(c, min_quality=Fraction(1, 2), center=(2, 1))) == [[0, 1, 2]]
    d = Fraction(1, 2 ** 60)
    assert rows(eg.fc_triples(c, min_quality=Fraction(1, 2) + d, center=(2, 1))) == []
    assert rows(eg.fc_triples(c, min_quality=Fraction(1, 2) - d, center=(2, 1))) == [[0, 1, 2]]
    assert rows(eg.fc_triples(c, min_quality=0)) == rows(eg.fc_triples(c))
    for opts in (["--top", "4"], ["--min-quality", "0.3", "--quality", "Linf"]):
        out = cli("enumerate", *opts, p).stdout
        want = [list(map(int, line.split()[:3])) for line in out.splitlines()]
        kw = {"top": 4} if opts[0] == "--top" else {"min_quality": Fraction(3, 10), "quality": "Linf"}
        assert rows(eg.fc_triples(c, **kw)) == want
    with pytest.raises(ValueError):
        eg.fc_triples(c, top=0)
    with pytest.raises(ValueError):
        eg.fc_triples(c, min_quality=-1)
