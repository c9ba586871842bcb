"""pytest plugin: run your function on every case of the conformance suite (docs/suite.md).

    pytest -p exactgrasp.pytest_plugin --exactgrasp-suite mypkg.planner:fc_triples

adds one test per case, `exactgrasp-suite[NAME]`: FUNCTION(contacts) (an exactgrasp Contacts)
must return the case's FC triples (any iterable of index triples, in any order; with
--exactgrasp-suite-pairs: the FC pairs). Outcomes as `exactgrasp suite run`: pass; fail with
verify's reason and exact margin for the first differences; tolerated (differences within
--exactgrasp-suite-tolerate-margin EPS / --exactgrasp-suite-tolerate-zero; the test passes);
crash (the function raised). The terminal summary is the CLI's scorecard: per tag, then
RESULT: pass P fail F tolerated T timeout 0 crash C of N.
"""
import importlib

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


def _load(spec):
    module, _, name = spec.partition(":")
    if not module or not name:
        raise pytest.UsageError(f"--exactgrasp-suite expects MODULE:FUNCTION, got '{spec}'")
    try:
        return getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError) as e:
        raise pytest.UsageError(f"--exactgrasp-suite {spec}: {e}") from None


class SuiteFailure(Exception):
    """A case the function got wrong (or raised on)."""


class SuiteItem(pytest.Item):
    def __init__(self, *, case, tags, fn, settings, **kw):
        super().__init__(**kw)
        self.case, self.tags, self.fn, self.settings = case, tags, fn, settings
        self.outcome = None

    def runtest(self):
        pairs, band, zero, scores = self.settings
        try:
            got = self.fn(self.case.contacts)
            listed = sorted(tuple(sorted(int(i) for i in g)) for g in got)
        except Exception as e:  # the function under test raised: a crash
            self._score(scores, "crash")
            raise SuiteFailure(f"crash: {type(e).__name__}: {e}") from e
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
    config._exactgrasp_suite_scores = scores = {}
    entries = {e.name: e for e in _suite.entries(version, tags)}
    for case in _suite.cases(version, tags, pairs):
        items.append(SuiteItem.from_parent(session, name=f"exactgrasp-suite[{case.name}]", case=case,
                                           tags=entries[case.name].tags, fn=fn,
                                           settings=(pairs, band, zero, scores)))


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
