"""pytest plugin: run your function on every case of the conformance suite (docs/suite.md).

    pytest -p exactgrasp.pytest_plugin --exactgrasp-suite mypkg.planner:fc_triples

adds one test per case, `exactgrasp-suite[NAME]`: FUNCTION(contacts) (an exactgrasp Contacts)
must return the case's FC triples (any iterable of index triples, in any order; with
--exactgrasp-suite-pairs: the FC pairs). Outcomes as `exactgrasp suite run`: pass; fail with
verify's reason and exact margin for the first differences; tolerated (differences within
--exactgrasp-suite-tolerate-margin EPS / --exactgrasp-suite-tolerate-zero; the test passes);
crash (the function raised, or its process died: an abort, a segfault); timeout (no answer
within --exactgrasp-suite-timeout SECONDS, default 10 as `suite run --timeout`). The terminal
summary is the CLI's scorecard: per tag, then RESULT: pass P fail F tolerated T timeout O crash C
of N.

Timeouts: each case runs in a child process forked for it (os.fork: the function and everything
the test session imported are there, nothing is pickled but the answer). The child is the leader
of its own process group; past the timeout the group is killed (SIGKILL) and the case is a
timeout, and the run goes on with the next case. A child that dies without answering is a crash
named by its signal or exit status. --exactgrasp-suite-timeout 0 calls the function in the pytest
process instead (no timeout, no protection: for functions that cannot run in a forked child).
"""
import importlib
import os
import pickle
import select
import signal
import time

import pytest

from . import verify
from . import suite as _suite

_OUTCOMES = ("pass", "fail", "tolerated", "timeout", "crash")


def pytest_addoption(parser):
    g = parser.getgroup("exactgrasp", "the exactgrasp conformance suite")
    g.addoption("--exactgrasp-suite", metavar="MODULE:FUNCTION", default=None,
                help="run FUNCTION(contacts) on every case of the suite and compare its FC triples")
    g.addoption("--exactgrasp-suite-tags", metavar="T[,T...]", default="",
                help="only cases with every one of these tags")
    g.addoption("--exactgrasp-suite-version", default="v1", help="the suite version (default v1)")
    g.addoption("--exactgrasp-suite-pairs", action="store_true", help="FUNCTION returns FC pairs")
    g.addoption("--exactgrasp-suite-tolerate-margin", metavar="EPS", default=None,
                help="differences with exact margin 0 < |m| <= EPS are tolerated (as verify)")
    g.addoption("--exactgrasp-suite-tolerate-zero", action="store_true",
                help="differences with margin exactly 0 are tolerated too")
    g.addoption("--exactgrasp-suite-timeout", metavar="SECONDS", type=float, default=10.0,
                help="a case without an answer within SECONDS is a timeout (each case in a forked child; "
                     "default 10; 0: in the pytest process, no timeout)")


def _load(spec):
    module, _, name = spec.partition(":")
    if not module or not name:
        raise pytest.UsageError(f"--exactgrasp-suite expects MODULE:FUNCTION, got '{spec}'")
    try:
        return getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError) as e:
        raise pytest.UsageError(f"--exactgrasp-suite {spec}: {e}") from None


def _call(fn, contacts):
    """FUNCTION(contacts) as ("answer", sorted index tuples) or ("crash", "TYPE: message")."""
    try:
        return "answer", sorted(tuple(sorted(int(i) for i in g)) for g in fn(contacts))
    except Exception as e:  # the function under test raised: a crash
        return "crash", f"{type(e).__name__}: {e}"


def _describe(status):
    """A child's wait status as the CLI names it: "signal 6: Aborted" or "exit status 3"."""
    if os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        return f"signal {sig}: {signal.strsignal(sig)}"
    return f"exit status {os.WEXITSTATUS(status)}"


def _run(fn, contacts, timeout):
    """_call in a child process forked for the case, killed (its process group) after `timeout`
    seconds: ("answer", list), ("crash", message) or ("timeout", message). timeout 0: in-process."""
    if not timeout:
        return _call(fn, contacts)
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: answer on the pipe, then leave without pytest's teardown
        try:
            os.close(r)
            os.setpgid(0, 0)
            data = pickle.dumps(_call(fn, contacts))
            with os.fdopen(w, "wb") as f:
                f.write(data)
        except BaseException:
            os._exit(70)
        os._exit(0)
    os.close(w)
    try:
        os.setpgid(pid, pid)  # also here: the group exists before a kill, whoever runs first
    except OSError:
        pass
    deadline = time.monotonic() + timeout
    chunks = []
    with os.fdopen(r, "rb", buffering=0) as pipe:
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0 or not select.select([pipe], [], [], remaining)[0]:
                for kill in (lambda: os.killpg(pid, signal.SIGKILL), lambda: os.kill(pid, signal.SIGKILL)):
                    try:
                        kill()
                    except OSError:
                        pass
                os.waitpid(pid, 0)
                return "timeout", f"no answer within {timeout:g} s (process group killed)"
            chunk = pipe.read(65536)
            if not chunk:
                break
            chunks.append(chunk)
    _, status = os.waitpid(pid, 0)
    if not chunks or status != 0:
        return "crash", f"the function's process died: {_describe(status)}"
    return pickle.loads(b"".join(chunks))


class SuiteFailure(Exception):
    """A case the function got wrong (or raised on)."""


class SuiteItem(pytest.Item):
    def __init__(self, *, case, tags, fn, settings, **kw):
        super().__init__(**kw)
        self.case, self.tags, self.fn, self.settings = case, tags, fn, settings
        self.outcome = None

    def runtest(self):
        pairs, band, zero, timeout, scores = self.settings
        kind, listed = _run(self.fn, self.case.contacts, timeout)
        if kind != "answer":  # crash or timeout: `listed` says what happened
            self._score(scores, kind)
            raise SuiteFailure(f"{kind}: {listed}")
        if set(listed) == set(self.case.expected):
            self._score(scores, "pass")
            return
        report = verify(self.case.contacts, listed or [], pairs=pairs, tolerate_margin=band, tolerate_zero=zero,
                        max_explained=3)
        if report.missing + report.extra == 0:
            self._score(scores, "tolerated")
            return
        lines = [f"fail: missing {report.missing} extra {report.extra}"]
        for d in report.differences:
            if d.explained and not d.tolerated:
                lines.append(f"  {d.kind} {' '.join(map(str, d.grasp))}: reason {d.key}: {d.reason}; "
                             f"margin {d.margin} (~{float(d.margin):.5g})")
        self._score(scores, "fail")
        raise SuiteFailure("\n".join(lines))

    def _score(self, scores, outcome):
        self.outcome = outcome
        for t in ["*"] + self.tags:
            scores.setdefault(t, dict.fromkeys(_OUTCOMES, 0))[outcome] += 1

    def repr_failure(self, excinfo):
        if isinstance(excinfo.value, SuiteFailure):
            return f"{self.case.name}: {excinfo.value}"
        return super().repr_failure(excinfo)

    def reportinfo(self):
        return self.case.name, None, f"exactgrasp-suite[{self.case.name}]"


def pytest_collection_modifyitems(session, config, items):
    spec = config.getoption("exactgrasp_suite")
    if not spec:
        return
    fn = _load(spec)
    version = config.getoption("exactgrasp_suite_version")
    tags = [t for t in config.getoption("exactgrasp_suite_tags").split(",") if t]
    pairs = config.getoption("exactgrasp_suite_pairs")
    band = config.getoption("exactgrasp_suite_tolerate_margin")
    zero = config.getoption("exactgrasp_suite_tolerate_zero")
    timeout = config.getoption("exactgrasp_suite_timeout")
    if not timeout >= 0 or timeout == float("inf"):
        raise pytest.UsageError(f"--exactgrasp-suite-timeout must be a finite number >= 0, got {timeout:g}")
    if timeout and not hasattr(os, "fork"):
        raise pytest.UsageError("--exactgrasp-suite-timeout needs os.fork (POSIX); give 0 to run in-process")
    config._exactgrasp_suite_scores = scores = {}
    entries = {e.name: e for e in _suite.entries(version, tags)}
    for case in _suite.cases(version, tags, pairs):
        items.append(SuiteItem.from_parent(session, name=f"exactgrasp-suite[{case.name}]", case=case,
                                           tags=entries[case.name].tags, fn=fn,
                                           settings=(pairs, band, zero, timeout, scores)))


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    scores = getattr(config, "_exactgrasp_suite_scores", None)
    if not scores:
        return
    tr = terminalreporter
    tr.section("exactgrasp suite")
    for tag in sorted(t for t in scores if t != "*"):
        c = scores[tag]
        if c["pass"] != sum(c.values()):
            tr.write_line(f"tag {tag} " + " ".join(f"{o} {c[o]}" for o in _OUTCOMES))
    c = scores["*"]
    tr.write_line("RESULT: " + " ".join(f"{o} {c[o]}" for o in _OUTCOMES) + f" of {sum(c.values())}")
