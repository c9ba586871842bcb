"""The Python module against the command line and the exact truth (ctest: python_module).

Environment: EXACTGRASP_BINARY (the CLI), EXACTGRASP_SOURCE_DIR (the repository);
PYTHONPATH must reach build/python.
"""
import contextlib
import glob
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
    assert rep.ok and rep.total == len(allt) and rep.held == len(allt)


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
    with pytest.raises(ValueError, match="unknown family"):
        eg.generate("no-such-family", 1)
    with pytest.raises(ValueError, match=r"<reported>:2: index 2: contact index 5 is out of range"):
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
        rep = eg.check(c, name)
        assert not rep.ok and rep.total == 1 and rep.failures[0][0] == (0, 1)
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
