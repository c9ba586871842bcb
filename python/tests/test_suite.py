"""exactgrasp.suite and its pytest plugin (docs/suite.md) against the command line's suite."""
import os
import shutil
import subprocess
import sys
import time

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
def _e3(contacts):  # the one errata case whose first cone is not the ray (1, 0): E3-missed
    return contacts.exact()[0][2:4] == (1, 1)
def hang_on_e3(contacts):
    if _e3(contacts):
        import time
        time.sleep(600)
    return exactgrasp.fc_triples(contacts).tolist()
def abort_on_e3(contacts):
    if _e3(contacts):
        import os
        os.abort()
    return exactgrasp.fc_triples(contacts).tolist()
'''


def run_plugin(tmp_path, function, *options):
    """pytest with the plugin on the errata cases (6), FUNCTION from PLANNERS: the finished run."""
    (tmp_path / "planners.py").write_text(PLANNERS)
    env = dict(os.environ)
    package_dir = os.path.dirname(os.path.dirname(os.path.abspath(eg.__file__)))  # the one imported here
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), package_dir])
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p", "exactgrasp.pytest_plugin",
                           "--exactgrasp-suite", f"planners:{function}", "--exactgrasp-suite-tags", "family:errata",
                           *options, str(tmp_path)], capture_output=True, text=True, env=env, cwd=tmp_path, timeout=120)


@pytest.mark.parametrize("function,status,result", [
    ("exact", 0, "RESULT: pass 6 fail 0 tolerated 0 timeout 0 crash 0 of 6"),
    ("all_of_them", 1, "RESULT: pass 3 fail 3 tolerated 0 timeout 0 crash 0 of 6"),
    ("boom", 1, "RESULT: pass 0 fail 0 tolerated 0 timeout 0 crash 6 of 6"),
])
def test_pytest_plugin_runs_a_function_on_every_case(tmp_path, function, status, result):
    r = run_plugin(tmp_path, function)
    assert r.returncode == status, r.stdout + r.stderr
    assert result in r.stdout
    if function == "all_of_them":
        assert "extra 0 1 2: reason " in r.stdout  # verify's reason for the wrong claim
        assert "tag family:errata pass 3 fail 3 " in r.stdout
    if function == "boom":
        assert "crash: RuntimeError: boom" in r.stdout


def test_pytest_plugin_a_hanging_case_is_a_timeout_and_the_run_goes_on(tmp_path):
    # hang_on_e3 sleeps 600 s on one case: with a 1 s timeout that case is a timeout (its process
    # group killed), the five others pass, and the whole run takes seconds, not minutes.
    t0 = time.monotonic()
    r = run_plugin(tmp_path, "hang_on_e3", "--exactgrasp-suite-timeout", "1")
    assert time.monotonic() - t0 < 60
    assert r.returncode == 1, r.stdout + r.stderr
    assert "RESULT: pass 5 fail 0 tolerated 0 timeout 1 crash 0 of 6" in r.stdout
    assert "errata-E3-missed-" in r.stdout and "timeout: no answer within 1 s" in r.stdout
    assert "tag erratum:E3 pass 0 fail 0 tolerated 0 timeout 1 crash 0" in r.stdout


def test_pytest_plugin_a_function_that_aborts_is_a_crash_and_the_run_goes_on(tmp_path):
    # os.abort() kills the forked child, not pytest: one crash named by its signal, five passes.
    r = run_plugin(tmp_path, "abort_on_e3")
    assert r.returncode == 1, r.stdout + r.stderr
    assert "RESULT: pass 5 fail 0 tolerated 0 timeout 0 crash 1 of 6" in r.stdout
    assert "crash: the function's process died: signal 6: Aborted" in r.stdout


@pytest.mark.parametrize("seconds", ["-1", "nan", "inf"])
def test_pytest_plugin_timeout_must_be_a_finite_number_at_least_0(tmp_path, seconds):
    r = run_plugin(tmp_path, "exact", "--exactgrasp-suite-timeout", seconds)
    assert r.returncode == 4, r.stdout + r.stderr  # pytest's usage error
    assert "--exactgrasp-suite-timeout must be a finite number >= 0" in r.stdout + r.stderr


def test_pytest_plugin_timeout_0_runs_in_process(tmp_path):
    # In-process (timeout 0) the functions see the pytest process: the same scores as forked.
    r = run_plugin(tmp_path, "all_of_them", "--exactgrasp-suite-timeout", "0")
    assert r.returncode == 1, r.stdout + r.stderr
    assert "RESULT: pass 3 fail 3 tolerated 0 timeout 0 crash 0 of 6" in r.stdout
