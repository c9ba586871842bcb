"""exactgrasp.suite and its pytest plugin (docs/suite.md) against the command line's suite."""
import os
import shutil
import subprocess
import sys

import pytest

import exactgrasp as eg
import exactgrasp.suite as egs

SOURCE = os.environ.get("EXACTGRASP_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
BINARY = os.environ.get("EXACTGRASP_BINARY", os.path.join(SOURCE, "build", "exactgrasp"))
V1 = os.path.join(SOURCE, "suite", "v1")


def test_digest_is_the_command_lines():
    r = subprocess.run([BINARY, "suite", "list"], capture_output=True, text=True, check=True)
    assert f"suite v1 sha256 {egs.DIGESTS['v1']} " in r.stderr
    assert len(r.stdout.splitlines()) == len(egs.entries())


def test_cases_are_the_exact_answer_triples_and_pairs():
    triples = egs.cases()
    assert len(triples) >= 990
    names = [c.name for c in triples]
    assert names == sorted(names) and egs.ids(triples) == names
    for c in triples:
        assert sorted(map(tuple, eg.fc_triples(c.contacts).tolist())) == c.expected, c.name
    pairs = egs.cases(tags=["family:errata"], pairs=True)
    assert len(pairs) == 6
    for c in pairs:
        assert sorted(map(tuple, eg.fc_pairs(c.contacts).tolist())) == c.expected


def test_tags_select_cases_with_every_tag():
    mu1 = egs.entries(tags=["mu1"])
    both = egs.entries(tags=["mu1", "family:a1"])
    assert 0 < len(both) < len(mu1)
    assert all("mu1" in e.tags and "family:a1" in e.tags for e in both)
    with pytest.raises(eg.InputError, match="no case of suite v1 has every tag"):
        egs.entries(tags=["no-such-tag"])
    with pytest.raises(eg.InputError, match="unknown suite version 'v0'"):
        egs.cases("v0")


def test_a_tampered_case_is_refused_naming_the_file(tmp_path, monkeypatch):
    shutil.copytree(V1, tmp_path / "v1")
    monkeypatch.setenv("EXACTGRASP_SUITE_DIR", str(tmp_path))
    assert len(egs.entries(tags=["family:errata"])) == 6  # the untouched copy loads
    name = egs.entries()[3].name
    f = tmp_path / "v1" / "cases" / (name + ".pairs")
    f.write_text(f.read_text() + "0 1\n")
    with pytest.raises(eg.InputError, match=f"cases/{name}.pairs: its sha256 is .* the file was changed"):
        egs.cases()


PLANNERS = '''
import exactgrasp
def exact(contacts):
    return exactgrasp.fc_triples(contacts).tolist()
def all_of_them(contacts):
    return [(0, 1, 2)]
def boom(contacts):
    raise RuntimeError("boom")
'''


@pytest.mark.parametrize("function,status,result", [
    ("exact", 0, "RESULT: pass 6 fail 0 tolerated 0 timeout 0 crash 0 of 6"),
    ("all_of_them", 1, "RESULT: pass 3 fail 3 tolerated 0 timeout 0 crash 0 of 6"),
    ("boom", 1, "RESULT: pass 0 fail 0 tolerated 0 timeout 0 crash 6 of 6"),
])
def test_pytest_plugin_runs_a_function_on_every_case(tmp_path, function, status, result):
    (tmp_path / "planners.py").write_text(PLANNERS)
    env = dict(os.environ)
    package_dir = os.path.dirname(os.path.dirname(os.path.abspath(eg.__file__)))  # the one imported here
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), package_dir])
    r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p", "exactgrasp.pytest_plugin",
                        "--exactgrasp-suite", f"planners:{function}", "--exactgrasp-suite-tags", "family:errata",
                        str(tmp_path)], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == status, r.stdout + r.stderr
    assert result in r.stdout
    if function == "all_of_them":
        assert "extra 0 1 2: reason " in r.stdout  # verify's reason for the wrong claim
        assert "tag family:errata pass 3 fail 3 " in r.stdout
    if function == "boom":
        assert "crash: RuntimeError: boom" in r.stdout
