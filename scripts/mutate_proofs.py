#!/usr/bin/python3
"""A mutation campaign against both proof checkers (issue 26; docs/verify.md, "Tamper evidence").

    /usr/bin/python3 scripts/mutate_proofs.py --seconds 1800 --seed 1 --bin-dir build [--out DIR]

Each round takes a contact set (the regression corpus tests/regression/*.json, the generator
families of `exactgrasp fuzz --keep`, or a small set made here: grids, axis normals, mu 0 and 1,
colocated and collinear contacts, lines of action, 2^-60 offsets; n = 3..12), makes an honest proof
(`exactgrasp certify [--complete] [--pairs] [--canonical --contacts-out set.txt]`) and the true FC
list (`exactgrasp enumerate [--pairs]`), applies one to three tamperings (to the proof, the contact
file, the grasp list or the claimed arity) and runs a checker: `exactgrasp-check` (the canonical
text form) or `exactgrasp check` (JSON lines), with --complete (nine rounds in ten) or without.

Whatever a checker accepts (exit 0) is a claim: the arity claimed (--pairs / --triples, the last
one given), the contact file given, and the grasp list given, or without one "every grasp is
proved" (the proof's FC lines are exactly the FC set; without --complete, "every line is true").
The judge recomputes the truth for the contact file given, read by its own reader (the contract
of docs/formats.md), with `exactgrasp enumerate --engine brute` and with a pure-Python exact
oracle (Fractions: a grasp is FC iff its wrenches have rank 3 and no plane through two of them has
all of them on one closed side), and checks the verdict's `about` line (the claimed arity, n and
the SHA-256 of the canonical contact text: the file's bytes for exactgrasp-check). An accepted
false claim, an `about` line naming something else, exit 3, another status, a signal or a timeout
is a finding; its files are kept in OUT/finding-NNNN-KIND/ with the command that reproduces it.
Quality rounds (three in ten; docs/formats.md "Quality certificates") certify a few grasps with
`exactgrasp certify --quality` under random parameters (metric, centre, torque scale, normalisation)
and a claim on eps^2 true for every line, tamper with the certificate (facets dropped, duplicated,
flipped, re-indexed, another line's; the plane, eps^2 or a grasp changed), the command line (another
metric, centre, torque scale, normalisation, claim or arity, the header sometimes forged to match)
or the contact file, and run `exactgrasp-check --quality` or `exactgrasp check --quality`; an
accepted run claims that every line's grasp has eps^2 REL Q under the command line's parameters,
which the judge recomputes with its own support-function oracle (Fractions, no hull), and that the
about line names exactly that claim.
Rounds without tampering (controls) must be accepted. Before the campaign the judge is tested on
deliberately false acceptances (a checker that says yes to everything): --self-test runs only that.

Exit status: 0 no finding; 1 a finding (or the self-test failed); 2 bad usage or set-up, or a
round the harness itself could not make (OUT/harness-errors.txt).
"""
import argparse
import hashlib
import itertools
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import time
import traceback
from fractions import Fraction

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TIMEOUT = 60.0  # seconds for one run of a tool: n <= 13 takes milliseconds


class Unreadable(Exception):
    """The judge's reader refuses a file (docs/formats.md's contract)."""


# ---------------------------------------------------------------------------------------------
# Reading what the checkers read, independently of them.

_FRACTION = re.compile(r'([+-]?)([0-9]+)/([0-9]+)')
_DECIMAL = re.compile(r'([+-]?)(?:([0-9]+)(?:\.([0-9]*))?|\.([0-9]+))(?:[eE]([+-]?[0-9]+))?')


def parse_number(text):
    """A number of docs/formats.md "Numbers: the grammar" (ASCII digits only) as a Fraction."""
    if not isinstance(text, str) or len(text) > 100000:
        raise Unreadable('not a number: %r' % (text,))
    m = _FRACTION.fullmatch(text)
    if m:
        if int(m.group(3)) == 0:
            raise Unreadable('a zero denominator: %r' % text)
        v = Fraction(int(m.group(2)), int(m.group(3)))
        return -v if m.group(1) == '-' else v
    m = _DECIMAL.fullmatch(text)
    if not m:
        raise Unreadable('not a number: %r' % text)
    sign, whole, frac, only_frac, exp = m.groups()
    if whole is None:
        whole, frac = '0', only_frac
    frac = frac or ''
    e = int(exp) if exp else 0
    if abs(e) > 100000:
        raise Unreadable('exponent out of range: %r' % text)
    v = Fraction(int(whole + frac), 10 ** len(frac)) * Fraction(10) ** e
    return -v if sign == '-' else v


_CANONICAL_INT = r'(?:0|-?[1-9][0-9]*)'
_CANONICAL_RATIONAL = re.compile(_CANONICAL_INT + r'(?:/[1-9][0-9]*)?')
_CANONICAL_INDEX = re.compile(r'0|[1-9][0-9]*')


def canonical_rational(text):
    """A rational of the canonical text form: an integer, or in lowest terms with denominator > 1."""
    if not _CANONICAL_RATIONAL.fullmatch(text):
        raise Unreadable('not a canonical rational: %r' % text)
    num, _, den = text.partition('/')
    v = Fraction(int(num), int(den) if den else 1)
    if den and (int(den) <= 1 or v.denominator != int(den)):
        raise Unreadable('not in lowest terms: %r' % text)
    return v


def stored_edges(e1, e2):
    """(left, right) as the reader stores edges [e1, e2]: left counter-clockwise of right."""
    if e1 == (0, 0) or e2 == (0, 0):
        raise Unreadable('a zero edge')
    cross = e2[0] * e1[1] - e2[1] * e1[0]
    if cross == 0 and e1[0] * e2[0] + e1[1] * e2[1] < 0:
        raise Unreadable('opposite edges')
    return (e2, e1) if cross < 0 else (e1, e2)


def normal_edges(n, mu):
    """The friction cone of normal n and coefficient mu: (n + mu n^perp, n - mu n^perp)."""
    if n == (0, 0) or mu < 0:
        raise Unreadable('a zero normal or mu < 0')
    t = (-n[1], n[0])
    return (n[0] + mu * t[0], n[1] + mu * t[1]), (n[0] - mu * t[0], n[1] - mu * t[1])


def read_canonical_contacts(data):
    """The canonical contact text (docs/formats.md): exactly 'x y lx ly rx ry\\n' per contact."""
    try:
        text = data.decode('ascii')
    except UnicodeDecodeError:
        raise Unreadable('not ASCII')
    if text and not text.endswith('\n'):
        raise Unreadable('the last line has no newline')
    out = []
    for k, line in enumerate(text.split('\n')[:-1] if text else [], 1):
        f = line.split(' ')
        if len(f) != 6:
            raise Unreadable('line %d: not six fields separated by single spaces' % k)
        q = [canonical_rational(s) for s in f]
        stored_edges((q[2], q[3]), (q[4], q[5]))  # nonzero, not opposite (the order is kept)
        out.append(tuple(q))
    return out


def _pair(v):
    if not isinstance(v, list) or len(v) != 2:
        raise Unreadable('expected a pair of numbers')
    return parse_number(v[0]), parse_number(v[1])


def read_json_contacts(data):
    """A JSON contact set: {"contacts": [{"p", "n", "mu"} | {"p", "edges"}, optional "id"]}."""
    try:
        text = data.decode('utf-8')
        doc = json.loads(text[1:] if text.startswith('\ufeff') else text, parse_int=str, parse_float=str,
                         parse_constant=lambda c: None)
    except (UnicodeDecodeError, ValueError) as e:
        raise Unreadable('not JSON: %s' % e)
    if not isinstance(doc, dict) or set(doc) != {'contacts'} or not isinstance(doc['contacts'], list):
        raise Unreadable('expected {"contacts": [...]}')
    out, ids = [], set()
    for c in doc['contacts']:
        if not isinstance(c, dict) or 'p' not in c or not set(c) <= {'p', 'n', 'mu', 'edges', 'id'}:
            raise Unreadable('a contact with missing or unknown keys')
        if 'id' in c:
            if not isinstance(c['id'], str) or c['id'] in ids:
                raise Unreadable('a bad or repeated id')
            ids.add(c['id'])
        p = _pair(c['p'])
        if 'edges' in c:
            if 'n' in c or 'mu' in c or not isinstance(c['edges'], list) or len(c['edges']) != 2:
                raise Unreadable('edges with n or mu, or not two edges')
            left, right = stored_edges(_pair(c['edges'][0]), _pair(c['edges'][1]))
        else:
            if 'n' not in c or 'mu' not in c:
                raise Unreadable('a contact without n and mu')
            left, right = normal_edges(_pair(c['n']), parse_number(c['mu']))
        out.append((p[0], p[1], left[0], left[1], right[0], right[1]))
    return out


def ascii_text(data):
    """A text file of exactgrasp's readers: ASCII after an optional UTF-8 byte order mark (which
    they skip: exact/reader.cpp, verify/report_reader.cpp)."""
    data = data[3:] if data.startswith(b'\xef\xbb\xbf') else data
    try:
        return data.decode('ascii')
    except UnicodeDecodeError:
        raise Unreadable('not ASCII')


def read_text_contacts(data):
    """Plain text without a header: 'x y nx ny mu' or 'x y lx ly rx ry' per line, '#' comments."""
    text = ascii_text(data)
    out = []
    for line in text.split('\n'):
        f = [t for t in re.split(r'[ \t\r,]+', line.split('#', 1)[0]) if t]
        if not f:
            continue
        q = [parse_number(t) for t in f]
        if len(q) == 5:
            left, right = normal_edges((q[2], q[3]), q[4])
        elif len(q) == 6:
            left, right = stored_edges((q[2], q[3]), (q[4], q[5]))
        else:
            raise Unreadable('a line of %d fields' % len(q))
        out.append((q[0], q[1], left[0], left[1], right[0], right[1]))
    return out


def read_contacts(data, name):
    """A contact file as exactgrasp reads it (JSON by name, else plain text)."""
    return read_json_contacts(data) if name.endswith('.json') else read_text_contacts(data)


def canonical_text(contacts):
    """The canonical contact text of a parsed set, whose SHA-256 the verdicts name."""
    return ''.join(' '.join(str(v) for v in c) + '\n' for c in contacts)


def read_grasp_list(data, arity, n):
    """A grasp list: per line `arity` indices separated by whitespace or commas; '#' comments."""
    text = ascii_text(data)
    out = []
    for k, line in enumerate(text.split('\n'), 1):
        tok = [t for t in re.split(r'[ \t\r,]+', line.split('#', 1)[0]) if t]
        if not tok:
            continue
        if len(tok) != arity or not all(re.fullmatch(r'[0-9]+', t) for t in tok):
            raise Unreadable('grasp list line %d: not %d indices' % (k, arity))
        g = tuple(sorted(int(t) for t in tok))
        if len(set(g)) != arity or g[-1] >= n:
            raise Unreadable('grasp list line %d: an index repeated or out of range' % k)
        out.append(g)
    return out


def _grasp(indices, size, n, what):
    """A grasp or cover as a sorted tuple of distinct indices below n."""
    if size is not None and len(indices) != size:
        raise Unreadable('%s: %d indices, expected %d' % (what, len(indices), size))
    g = tuple(sorted(indices))
    if len(set(g)) != len(g) or (g and (g[0] < 0 or g[-1] >= n)):
        raise Unreadable('%s: an index repeated or out of range' % what)
    return g


def read_text_proof(data, n):
    """The lines of a canonical text proof, read leniently (their meaning, not their syntax):
    (header arity, header count, [(kind, grasp or cover)])."""
    try:
        text = data.decode('ascii')
    except UnicodeDecodeError:
        raise Unreadable('not ASCII')
    lines = [l.split() for l in text.split('\n')]
    lines = [l for l in lines if l]
    if not lines or lines[0][0] != 'p' or len(lines[0]) != 3:
        raise Unreadable('no header')
    ints = lambda ts: [int(t) for t in ts if re.fullmatch(r'[+-]?[0-9]+', t)]
    head = ints(lines[0][1:])
    if len(head) != 2:
        raise Unreadable('a bad header')
    arity, count = head
    body = []
    for t in lines[1:]:
        v = ints(t[1:])
        if len(v) != len(t) - 1 or arity not in (2, 3):
            raise Unreadable('a field that is not an integer')
        if t[0] == 'f' and len(v) == 3 * arity + 3:
            body.append(('f', _grasp(v[:arity], arity, n, 'f line')))
        elif t[0] == 'n' and len(v) == 3 + arity:
            body.append(('n', _grasp(v[3:], arity, n, 'n line')))
        elif t[0] == 's' and len(v) >= 4 and len(v) == 4 + v[3]:
            body.append(('s', _grasp(v[4:], None, n, 's line')))
        else:
            raise Unreadable('a line of no kind: %r' % ' '.join(t))
    return arity, count, body


def read_json_proof(data, arity, n):
    """The lines of a JSON-lines proof, read leniently: [(kind, grasp or cover)]."""
    try:
        text = data.decode('utf-8')
    except UnicodeDecodeError:
        raise Unreadable('not UTF-8')
    body = []
    for line in text.split('\n'):
        # Read leniently: a byte order mark is skipped on any line (exactgrasp allows one only at
        # the start of the file, and refuses it elsewhere: a rejection, never an acceptance).
        line = line[1:] if line.startswith('\ufeff') else line
        if not line.strip():
            continue
        try:
            d = json.loads(line, parse_int=str, parse_float=lambda s: None)
        except ValueError:
            raise Unreadable('not JSON: %r' % line)
        if not isinstance(d, dict) or not isinstance(d.get('fc'), bool):
            raise Unreadable('no "fc"')
        key = 'grasp' if 'grasp' in d else 'contacts'
        raw = d.get(key)
        if not isinstance(raw, list) or not all(isinstance(x, str) and re.fullmatch(r'-?[0-9]+', x) for x in raw):
            raise Unreadable('indices that are not integers')
        idx = [int(x) for x in raw]
        if key == 'grasp':
            body.append(('f' if d['fc'] else 'n', _grasp(idx, arity, n, 'grasp')))
        elif d['fc']:
            raise Unreadable('a cover claiming FC')
        else:
            body.append(('s', _grasp(idx, None, n, 'cover')))
    return body


def canonical_proof_problem(data):
    """Why a text proof is not in the canonical syntax (docs/formats.md "Proofs"), or None."""
    try:
        text = data.decode('ascii')
    except UnicodeDecodeError:
        return 'not ASCII'
    if not text.endswith('\n'):
        return 'the last line has no newline'
    lines = text.split('\n')[:-1]
    idx, num = r'(?:0|[1-9][0-9]*)', _CANONICAL_INT
    m = re.fullmatch(r'p ([23]) (%s)' % idx, lines[0]) if lines else None
    if not m:
        return 'not a header'
    a = int(m.group(1))
    pos = r'[0-%d]' % (2 * a - 1)
    f = re.compile(r'f(?: %s){%d}(?: %s){3}(?: %s){%d}' % (idx, a, pos, num, 2 * a))
    nl = re.compile(r'n(?: %s){3}(?: %s){%d}' % (num, idx, a))
    s = re.compile(r's(?: %s){3} (%s)((?: %s)*)' % (num, idx, idx))
    for k, line in enumerate(lines[1:], 2):
        ms = s.fullmatch(line)
        if f.fullmatch(line) or nl.fullmatch(line):
            continue
        if ms and int(ms.group(1)) == len(ms.group(2).split()):
            continue
        return 'line %d is not canonical: %r' % (k, line)
    return None


# ---------------------------------------------------------------------------------------------
# The oracle: exact, pure Python, from the definition.

def primitive_wrenches(contacts):
    """Per contact its left and right wrench (f_x, f_y, p x f) as coprime integers (a positive
    multiple: FC does not change)."""
    out = []
    for x, y, lx, ly, rx, ry in contacts:
        for fx, fy in ((lx, ly), (rx, ry)):
            w = (fx, fy, x * fy - y * fx)
            d = math.lcm(*(c.denominator for c in w))
            z = [int(c * d) for c in w]
            g = math.gcd(*z)
            out.append(tuple(c // g for c in z))
    return out


def _det(a, b, c):
    return (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0]))


def positively_spans(ws):
    """Whether wrenches ws positively span R^3: rank 3 and no plane through two of them (their
    cross product) with all of them on one closed side."""
    if not any(_det(*t) for t in itertools.combinations(ws, 3)):
        return False
    for a, b in itertools.combinations(ws, 2):
        v = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
        if v == (0, 0, 0):
            continue
        dots = [v[0] * w[0] + v[1] * w[1] + v[2] * w[2] for w in ws]
        if all(d >= 0 for d in dots) or all(d <= 0 for d in dots):
            return False
    return True


def fc_set(contacts, arity):
    """Every FC grasp (sorted index tuples) of `arity` contacts."""
    ws = primitive_wrenches(contacts)
    return {g for g in itertools.combinations(range(len(contacts)), arity)
            if positively_spans([ws[2 * i + e] for i in g for e in (0, 1)])}


# ---------------------------------------------------------------------------------------------
# Contact sets made here (the degeneracies of real data), written as JSON or plain text.

MUS = [Fraction(0), Fraction(0), Fraction(1), Fraction(1), Fraction(1, 2), Fraction(1, 3), Fraction(2)]
AXES = [(1, 0), (-1, 0), (0, 1), (0, -1)]


def _small(rng, k=3):
    return Fraction(rng.randint(-k, k))


def _normal(rng):
    while True:
        n = (rng.randint(-2, 2), rng.randint(-2, 2))
        if n != (0, 0):
            return n


def gen_grid_box(rng, n):
    """Grid points on a W x H box with inward axis normals (corners: an axis or the diagonal)."""
    w, h = rng.randint(1, 4), rng.randint(1, 4)
    out = []
    for _ in range(n):
        side = rng.randrange(4)
        t = rng.randint(0, w if side < 2 else h)
        p, nrm = [((t, 0), (0, 1)), ((t, h), (0, -1)), ((0, t), (1, 0)), ((w, t), (-1, 0))][side]
        if p in ((0, 0), (w, 0), (0, h), (w, h)) and rng.random() < 0.5:
            nrm = (1 if p[0] == 0 else -1, 1 if p[1] == 0 else -1)
        out.append({'p': p, 'n': nrm, 'mu': rng.choice(MUS)})
    return out


def gen_axis(rng, n):
    return [{'p': (_small(rng), _small(rng)), 'n': rng.choice(AXES), 'mu': rng.choice(MUS)} for _ in range(n)]


def gen_colocated(rng, n):
    points = [(_small(rng, 2), _small(rng, 2)) for _ in range(rng.randint(1, 3))]
    return [{'p': rng.choice(points), 'n': _normal(rng), 'mu': rng.choice(MUS)} for _ in range(n)]


def gen_collinear(rng, n):
    a, b = rng.choice([Fraction(0), Fraction(1), Fraction(-1), Fraction(1, 2)]), _small(rng, 2)
    d = (1, a)
    out = []
    for _ in range(n):
        t = _small(rng)
        kind = rng.randrange(3)
        nrm = _normal(rng) if kind == 0 else (-d[1], d[0]) if kind == 1 else d
        if rng.random() < 0.5:
            nrm = (-nrm[0], -nrm[1])
        out.append({'p': (t, a * t + b), 'n': nrm, 'mu': rng.choice(MUS)})
    return out


def gen_lines_of_action(rng, n):
    """Frictionless contacts on common lines with normals along them (rank-deficient grasps)."""
    out = []
    while len(out) < n:
        q, d = (_small(rng, 2), _small(rng, 2)), _normal(rng)
        for _ in range(rng.randint(2, 4)):
            t = _small(rng, 2)
            s = rng.choice([1, -1])
            out.append({'p': (q[0] + t * d[0], q[1] + t * d[1]), 'n': (s * d[0], s * d[1]),
                        'mu': Fraction(0) if rng.random() < 0.8 else rng.choice(MUS)})
    return out[:n]


def gen_edges(rng, n):
    """Small integer explicit edges, either order, parallel ones (frictionless) included."""
    out = []
    for _ in range(n):
        while True:
            e1, e2 = _normal(rng), _normal(rng)
            if rng.random() < 0.2:
                e2 = (2 * e1[0], 2 * e1[1])
            if e1[0] * e2[1] != e1[1] * e2[0] or e1[0] * e2[0] + e1[1] * e2[1] > 0:
                break
        out.append({'p': (_small(rng), _small(rng)), 'edges': (e1, e2)})
    return out


GENERATORS = [gen_grid_box, gen_axis, gen_colocated, gen_collinear, gen_lines_of_action, gen_edges]


def generate(rng, n):
    """A contact set of n contacts from one of the generators, sometimes moved by 2^-60."""
    gen = rng.choice(GENERATORS)
    cs = gen(rng, n)
    if rng.random() < 0.15:
        c = rng.choice(cs)
        key = rng.choice([k for k in c if k != 'mu'])
        eps = Fraction(rng.choice([1, -1]), 2 ** 60)
        if key == 'edges':
            e = [list(x) for x in c['edges']]
            e[rng.randrange(2)][rng.randrange(2)] += eps
            c['edges'] = tuple(tuple(x) for x in e)
        else:
            v = list(c[key])
            v[rng.randrange(2)] += eps
            c[key] = tuple(v)
    return gen.__name__[4:], cs


def write_generated(rng, cs):
    """A generated set as (file suffix, bytes): JSON (strings or JSON numbers) or plain text."""
    form = rng.randrange(3)
    if form == 0 and all('n' in c for c in cs):
        return '.txt', ''.join('%s %s %s %s %s\n' % (c['p'][0], c['p'][1], c['n'][0], c['n'][1], c['mu'])
                               for c in cs).encode()
    if form == 1:
        lines = []
        for c in cs:
            l, r = (c['edges'] if 'edges' in c else normal_edges(c['n'], c['mu']))
            lines.append(' '.join(str(v) for v in (c['p'][0], c['p'][1], l[0], l[1], r[0], r[1])))
        return '.txt', ('\n'.join(lines) + '\n').encode()
    bare = rng.random() < 0.3  # integers as JSON numbers

    def num(v):
        v = Fraction(v)
        return int(v) if bare and v.denominator == 1 else str(v)
    out = []
    for c in cs:
        d = {'p': [num(c['p'][0]), num(c['p'][1])]}
        if 'edges' in c:
            d['edges'] = [[num(x) for x in e] for e in c['edges']]
        else:
            d['n'], d['mu'] = [num(c['n'][0]), num(c['n'][1])], num(c['mu'])
        out.append(d)
    return '.json', json.dumps({'contacts': out}).encode()


# ---------------------------------------------------------------------------------------------
# Running the tools.

def run(argv, timeout=TIMEOUT):
    """(status, stdout, stderr): status is the exit status, -N for signal N, or 'timeout'."""
    try:
        p = subprocess.run(argv, capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired as e:
        return 'timeout', e.stdout or b'', e.stderr or b''
    return p.returncode, p.stdout, p.stderr


class Tools:
    """exactgrasp and exactgrasp-check of --bin-dir, with the honest materials they make."""

    def __init__(self, bin_dir, work):
        self.eg = os.path.join(bin_dir, 'exactgrasp')
        self.check = os.path.join(bin_dir, 'exactgrasp-check')
        for exe in (self.eg, self.check):
            if not os.access(exe, os.X_OK):
                raise SystemExit('mutate_proofs: no executable %s (build it, or give --bin-dir)' % exe)
        self.work = work
        self.honest_cache, self.truth_cache = {}, {}

    def must(self, argv):
        rc, out, err = run(argv)
        if rc != 0:
            raise RuntimeError('%s: exit %s: %s' % (' '.join(argv), rc, err.decode(errors='replace')))
        return out

    def honest(self, base, data, form, arity, complete):
        """(proof bytes, canonical contact bytes) that exactgrasp certify writes for the base."""
        key = (hashlib.sha256(data).hexdigest(), base.rsplit('.', 1)[-1], form, arity, complete)
        if key not in self.honest_cache:
            proof, cset = os.path.join(self.work, 'honest.proof'), os.path.join(self.work, 'honest.set.txt')
            argv = [self.eg, 'certify'] + (['--complete'] if complete else []) + (['--pairs'] if arity == 2 else [])
            if form == 'text':
                argv += ['--canonical']
            self.must(argv + ['--contacts-out', cset, '-o', proof, base])
            with open(proof, 'rb') as f, open(cset, 'rb') as g:
                self.honest_cache[key] = (f.read(), g.read())
        return self.honest_cache[key]

    def enumerate_list(self, path, arity, engine='exact'):
        """(status, the grasp list) of `exactgrasp enumerate [--pairs] --engine ENGINE path`."""
        rc, out, _ = run([self.eg, 'enumerate', '--engine', engine, '--threads', '1', '--no-progress']
                         + (['--pairs'] if arity == 2 else []) + [path])
        return rc, out


# ---------------------------------------------------------------------------------------------
# A round: what is given to a checker.

class Round:
    def __init__(self, **kw):
        self.__dict__.update(kw)
        self.kinds = []

    def claimed_arity(self):
        """The arity the flags claim: the last of --pairs / --triples, else triples."""
        a = 3
        for f in (quality_flags(self.qp) if is_quality(self) else self.flags):
            a = 2 if f == '--pairs' else 3 if f == '--triples' else a
        return a

    def argv(self, tools, names):
        if is_quality(self):
            exe = [tools.check] if self.checker == 'qual-std' else [tools.eg, 'check']
            return exe + quality_flags(self.qp) + [names['contacts'], names['proof']]
        exe = [tools.check] if self.checker == 'text' else [tools.eg, 'check']
        return (exe + (['--complete'] if self.complete else []) + self.flags
                + [names['contacts'], names['proof']] + ([names['grasps']] if self.grasps is not None else []))


def split_lines(text):
    lines = text.split('\n')
    return (lines[:-1], True) if lines and lines[-1] == '' else (lines, False)


def join_lines(lines, newline=True):
    return '\n'.join(lines) + ('\n' if newline and lines else '')


def body_start(r):
    return 1 if r.checker == 'text' else 0


FULL_WIDTH = {ord('0') + k: 0xFF10 + k for k in range(10)}


def number_variant(tok, rng):
    """Another text for a number: +-1, 0, -0, +1, 01, 1.0, full-width digits, and more."""
    try:
        v = int(tok)
    except ValueError:
        v = 1
    return rng.choice([
        str(v + 1), str(v - 1), '0', '-0', '+1', '01', '1.0', tok.translate(FULL_WIDTH), '+' + tok,
        '0' + tok, tok + '.0', str(-v), str(2 * v), str(v + 2 ** 64), tok + '/1', '1/' + tok, tok + 'e0',
        ' ' + tok, tok + ' ', '', '1', str(v * 3)])


# ----- tamperings: each changes the round and returns True, or False when it does not apply.

TAMPERS = {}


def tamper(name, forms=('text', 'json'), needs_list=False):
    def deco(f):
        TAMPERS[name] = (f, forms, needs_list)
        return f
    return deco


def _pick_body(r, rng, kinds=None):
    """(lines, newline, index of a random body line of the given kinds) or None."""
    lines, nl = split_lines(r.proof)
    cand = [k for k in range(body_start(r), len(lines)) if kinds is None or _kind(r, lines[k]) in kinds]
    return (lines, nl, rng.choice(cand)) if cand else None


def _is_index(s):
    return re.fullmatch(r'[0-9]+', s) is not None


def _kind(r, line):
    if r.checker == 'text':
        return line[:1]
    try:
        d = json.loads(line)
    except ValueError:
        return '?'
    if not isinstance(d, dict):
        return '?'
    return 's' if 'contacts' in d else 'f' if d.get('fc') is True else 'n'


@tamper('drop-line')
def t_drop(r, rng, ctx):
    lines, nl = split_lines(r.proof)
    lo = 0 if r.checker == 'text' and rng.random() < 0.05 else body_start(r)  # the header too
    if len(lines) <= lo:
        return False
    del lines[rng.randrange(lo, len(lines))]
    r.proof = join_lines(lines, nl)
    return True


@tamper('duplicate-line')
def t_duplicate(r, rng, ctx):
    p = _pick_body(r, rng)
    if not p:
        return False
    lines, nl, k = p
    lines.insert(rng.randint(body_start(r), len(lines)), lines[k])
    r.proof = join_lines(lines, nl)
    return True


@tamper('swap-lines')
def t_swap(r, rng, ctx):
    lines, nl = split_lines(r.proof)
    lo = 0 if rng.random() < 0.1 else body_start(r)
    if len(lines) - lo < 2:
        return False
    a, b = rng.sample(range(lo, len(lines)), 2)
    lines[a], lines[b] = lines[b], lines[a]
    r.proof = join_lines(lines, nl)
    return True


@tamper('reorder-lines')
def t_reorder(r, rng, ctx):
    lines, nl = split_lines(r.proof)
    s = body_start(r)
    if len(lines) - s < 2:
        return False
    body = lines[s:]
    rng.shuffle(body)
    r.proof = join_lines(lines[:s] + body, nl)
    return True


@tamper('truncate')
def t_truncate(r, rng, ctx):
    if len(r.proof) < 2:
        return False
    r.proof = r.proof[:rng.randrange(1, len(r.proof))]
    return True


@tamper('number')
def t_number(r, rng, ctx):
    """One number of the proof (header, index, basis, lambda, normal) given another text."""
    lines, nl = split_lines(r.proof)
    if not lines:
        return False
    k = rng.randrange(len(lines))
    spans = [m.span() for m in re.finditer(r'-?[0-9]+', lines[k])]
    if not spans:
        return False
    a, b = rng.choice(spans)
    lines[k] = lines[k][:a] + number_variant(lines[k][a:b], rng) + lines[k][b:]
    r.proof = join_lines(lines, nl)
    return True


def _json_line(line):
    try:
        d = json.loads(line)
        return d if isinstance(d, dict) else None
    except ValueError:
        return None


def _dump(d):
    return json.dumps(d, separators=(',', ':'))


@tamper('index')
def t_index(r, rng, ctx):
    """A contact index, basis position or cover count changed: +-1, or any value up to n."""
    p = _pick_body(r, rng, 'fns')
    if not p:
        return False
    lines, nl, k = p
    new = lambda v: rng.choice([v + 1, max(v - 1, 0), rng.randint(0, ctx['n']), 0])
    if r.checker == 'text':
        t = lines[k].split(' ')
        a = r.arity
        spots = {'f': range(1, 1 + a + 3), 'n': range(4, 4 + a), 's': range(4, len(t))}.get(t[0], [])
        spots = [i for i in spots if i < len(t) and _is_index(t[i])]
        if not spots:
            return False
        i = rng.choice(spots)
        t[i] = str(new(int(t[i])))
        lines[k] = ' '.join(t)
    else:
        d = _json_line(lines[k])
        keys = [x for x in ('grasp', 'contacts', 'basis') if isinstance(d and d.get(x), list) and d[x]]
        if not keys:
            return False
        key = rng.choice(keys)
        i = rng.randrange(len(d[key]))
        if not isinstance(d[key][i], int):
            return False
        d[key][i] = new(d[key][i])
        lines[k] = _dump(d)
    r.proof = join_lines(lines, nl)
    return True


def _cover_edit(r, rng, ctx, add):
    p = _pick_body(r, rng, 's')
    if not p:
        return False
    lines, nl, k = p
    if r.checker == 'text':
        t = lines[k].split(' ')
        if len(t) < 5:  # a line an earlier tampering cut short
            return False
        cs = [int(x) for x in t[5:] if _is_index(x)]
        fix_count = rng.random() < 0.8
    else:
        d = _json_line(lines[k])
        cs = [x for x in d['contacts'] if isinstance(x, int)]
    if add:
        free = [c for c in range(ctx['n']) if c not in cs]
        if not free:
            return False
        cs = sorted(cs + [rng.choice(free)]) if rng.random() < 0.9 else cs + [rng.choice(free)]
    else:
        if not cs:
            return False
        del cs[rng.randrange(len(cs))]
    if r.checker == 'text':
        m = str(len(cs)) if fix_count else t[4]
        lines[k] = ' '.join(t[:4] + [m] + [str(c) for c in cs])
    else:
        d['contacts'] = cs
        lines[k] = _dump(d)
    r.proof = join_lines(lines, nl)
    return True


@tamper('cover-add-contact')
def t_cover_add(r, rng, ctx):
    return _cover_edit(r, rng, ctx, True)


@tamper('cover-remove-contact')
def t_cover_remove(r, rng, ctx):
    return _cover_edit(r, rng, ctx, False)


@tamper('line-kind')
def t_line_kind(r, rng, ctx):
    """f/n/s letters exchanged (text); "fc" flipped or "grasp" and "contacts" exchanged (JSON)."""
    p = _pick_body(r, rng)
    if not p:
        return False
    lines, nl, k = p
    if r.checker == 'text':
        if not lines[k]:
            return False
        lines[k] = rng.choice([c for c in 'fnsp' if c != lines[k][0]]) + lines[k][1:]
    else:
        d = _json_line(lines[k])
        if d is None:
            return False
        if rng.random() < 0.5:
            d['fc'] = not d.get('fc')
        elif 'grasp' in d:
            d['contacts'] = d.pop('grasp')
        elif 'contacts' in d:
            d['grasp'] = d.pop('contacts')
        lines[k] = _dump(d)
    r.proof = join_lines(lines, nl)
    return True


def _some_normal(r, rng, lines):
    """A normal of some not-FC line of the proof, or a small random one."""
    for line in rng.sample(lines, len(lines)):
        if r.checker == 'text' and line[:1] in 'ns':
            return line.split(' ')[1:4]
        d = _json_line(line) if r.checker == 'json' else None
        if d and 'normal' in d:
            return d['normal']
    return [str(rng.randint(-3, 3)) for _ in range(3)]


@tamper('fc-line-to-not-fc')
def t_fc_to_not(r, rng, ctx):
    """An FC grasp's line replaced by a not-FC line with a normal taken from another line."""
    p = _pick_body(r, rng, 'f')
    if not p:
        return False
    lines, nl, k = p
    v = _some_normal(r, rng, lines)
    if r.checker == 'text':
        t = lines[k].split(' ')
        lines[k] = ' '.join(['n'] + list(v) + t[1:1 + r.arity])
    else:
        d = _json_line(lines[k])
        lines[k] = _dump({'grasp': d.get('grasp', []), 'fc': False, 'normal': [str(x) for x in v]})
    if rng.random() < 0.5:
        lines.insert(k, lines[k])  # and claim it twice
    r.proof = join_lines(lines, nl)
    return True


@tamper('not-fc-claimed-fc')
def t_claim_fc(r, rng, ctx):
    """A line claiming some grasp FC with made-up lambdas (added, or replacing a not-FC line)."""
    lines, nl = split_lines(r.proof)
    g = sorted(rng.sample(range(ctx['n']), r.arity)) if ctx['n'] >= r.arity else None
    if g is None:
        return False
    lam = [str(rng.choice([1, 1, 2, 3])) for _ in range(2 * r.arity)]
    if r.checker == 'text':
        line = ' '.join(['f'] + [str(x) for x in g] + ['0', '1', '2'] + lam)
    else:
        line = _dump({'grasp': g, 'fc': True, 'basis': [0, 1, 2], 'lambda': lam})
    lines.insert(rng.randint(body_start(r), len(lines)), line)
    r.proof = join_lines(lines, nl)
    return True


@tamper('scale-lambda-or-normal')
def t_scale(r, rng, ctx):
    """Every lambda of an FC line, or a normal, multiplied by 2, 3 or -1 (a positive factor keeps
    an FC line true; a cover's normal must stay primitive in the text form)."""
    p = _pick_body(r, rng, 'fns')
    if not p:
        return False
    lines, nl, k = p
    s = rng.choice([2, 3, -1, Fraction(1, 3)])
    mul = lambda x: str(Fraction(x) * s) if re.fullmatch(r'-?[0-9]+(/[0-9]+)?', str(x)) else x
    if r.checker == 'text':
        t = lines[k].split(' ')
        if len(t) < 4:  # a line an earlier tampering cut short
            return False
        rng_ = range(1 + r.arity + 3, len(t)) if t[0] == 'f' else range(1, 4)
        for i in rng_:
            t[i] = mul(t[i])
        lines[k] = ' '.join(t)
    else:
        d = _json_line(lines[k])
        key = 'lambda' if 'lambda' in d else 'normal'
        if not isinstance(d.get(key), list):
            return False
        d[key] = [mul(x) for x in d[key]]
        lines[k] = _dump(d)
    r.proof = join_lines(lines, nl)
    return True


@tamper('line-of-another-proof')
def t_other_line(r, rng, ctx):
    """A line of the honest proof of another contact set inserted or put in place of one."""
    other = ctx['other_proof']
    olines, _ = split_lines(other)
    olines = olines[body_start(r):]
    if not olines:
        return False
    lines, nl = split_lines(r.proof)
    line = rng.choice(olines)
    if len(lines) > body_start(r) and rng.random() < 0.5:
        lines[rng.randrange(body_start(r), len(lines))] = line
    else:
        lines.insert(rng.randint(body_start(r), len(lines)), line)
    r.proof = join_lines(lines, nl)
    return True


@tamper('header', forms=('text',))
def t_header(r, rng, ctx):
    """p 2 N vs p 3 N, N +- 1, N = 0, no header, two headers, a header with more fields."""
    lines, nl = split_lines(r.proof)
    if not lines or not lines[0].startswith('p '):
        return False
    t = lines[0].split(' ')
    if len(t) != 3:
        return False
    v = rng.randrange(7)
    if v == 0:
        t[1] = '2' if t[1] == '3' else '3'
    elif v in (1, 2):
        t[2] = str(max(int(t[2]) + (1 if v == 1 else -1), 0)) if _is_index(t[2]) else t[2]
    elif v == 3:
        t[2] = '0'
    elif v == 4:
        del lines[0]
        r.proof = join_lines(lines, nl)
        return True
    elif v == 5:
        lines.insert(1, lines[0])
    else:
        t.append(rng.choice(['0', 'x', t[2]]))
    lines[0] = ' '.join(t)
    r.proof = join_lines(lines, nl)
    return True


@tamper('arity-confusion')
def t_arity(r, rng, ctx):
    """The other arity claimed: a pairs proof as triples and vice versa (--pairs vs default,
    both flags), sometimes with the header or the grasp list made to match the claim."""
    v = rng.randrange(4)
    if v == 3:
        r.flags = rng.choice([['--pairs', '--triples'], ['--triples', '--pairs'], ['--pairs', '--pairs']])
        return True
    other = 5 - r.claimed_arity()
    r.flags = ['--pairs'] if other == 2 else rng.choice([[], ['--triples']])
    if v == 1 and r.checker == 'text':
        lines, nl = split_lines(r.proof)
        if lines and lines[0].startswith('p '):
            lines[0] = 'p %d %s' % (other, lines[0].split(' ')[-1])
            r.proof = join_lines(lines, nl)
    if v == 2 and r.complete:
        r.grasps = ctx['truth_lists'][other]  # the true list of the claimed arity
    return True


def _contact_records(r):
    """The contact file as (form, records): 'json' with a list of raw contact dicts, or 'text'
    with token lists (one per contact line); None if it no longer parses that way."""
    if r.contacts_name.endswith('.json'):
        try:
            doc = json.loads(r.contacts.decode('utf-8'), parse_int=str, parse_float=str)
            return 'json', list(doc['contacts'])
        except (ValueError, UnicodeDecodeError, TypeError, KeyError):
            return None
    try:
        text = r.contacts.decode('utf-8')
    except UnicodeDecodeError:
        return None
    return 'text', [l.split(' ') for l in text.split('\n') if l.strip()]


def _put_records(r, form, recs):
    if form == 'json':
        r.contacts = json.dumps({'contacts': recs}).encode()
    else:
        r.contacts = ''.join(' '.join(t) + '\n' for t in recs).encode()


def _number_slots(form, recs):
    """(record, container, key) of every number of the contact records."""
    slots = []
    for i, c in enumerate(recs):
        if form == 'text':
            slots += [(i, c, k) for k in range(len(c))]
        elif isinstance(c, dict):
            for key in ('p', 'n'):
                if isinstance(c.get(key), list):
                    slots += [(i, c[key], k) for k in range(len(c[key]))]
            if 'mu' in c:
                slots.append((i, c, 'mu'))
            for e in c.get('edges', []) if isinstance(c.get('edges'), list) else []:
                if isinstance(e, list):
                    slots += [(i, e, k) for k in range(len(e))]
    return slots


def _move(r, rng, delta):
    got = _contact_records(r)
    if not got:
        return False
    form, recs = got
    slots = _number_slots(form, recs)
    if not slots:
        return False
    _, box, k = rng.choice(slots)
    try:
        v = parse_number(box[k])
    except Unreadable:
        return False
    box[k] = str(v + rng.choice([delta, -delta]))
    _put_records(r, form, recs)
    return True


@tamper('contact-moved-by-1')
def t_move1(r, rng, ctx):
    return _move(r, rng, Fraction(1))


@tamper('contact-moved-by-2^-60')
def t_move_tiny(r, rng, ctx):
    return _move(r, rng, Fraction(1, 2 ** 60))


@tamper('contact-number-form')
def t_number_form(r, rng, ctx):
    """A contact number written another way: +x, 0x, x.0, 2x/2, -0, full-width, x e0 ...
    (the same number for exactgrasp's reader, never canonical)."""
    got = _contact_records(r)
    if not got:
        return False
    form, recs = got
    slots = _number_slots(form, recs)
    if not slots:
        return False
    _, box, k = rng.choice(slots)
    s = box[k]
    if not isinstance(s, str):
        return False
    box[k] = rng.choice(['+' + s, '0' + s if s[:1] != '-' else '-0' + s[1:], s + '.0' if '/' not in s else s,
                         '-0' if s == '0' else s + 'e0' if '/' not in s else s, s.translate(FULL_WIDTH),
                         '2/2' if s == '1' else s + '/1' if '/' not in s else s, ' ' + s, s + '\t'])
    _put_records(r, form, recs)
    return True


@tamper('contact-edges-swapped')
def t_edges_swap(r, rng, ctx):
    got = _contact_records(r)
    if not got or not got[1]:
        return False
    form, recs = got
    c = rng.choice(recs)
    if form == 'text':
        if len(c) != 6:
            return False
        c[2:4], c[4:6] = c[4:6], c[2:4]
    elif isinstance(c, dict) and isinstance(c.get('edges'), list) and len(c['edges']) == 2:
        c['edges'] = [c['edges'][1], c['edges'][0]]
    else:
        try:
            left, right = normal_edges(_pair(c['n']), parse_number(c['mu']))
        except (Unreadable, KeyError, TypeError):
            return False
        del c['n'], c['mu']
        c['edges'] = [[str(x) for x in right], [str(x) for x in left]]
    _put_records(r, form, recs)
    return True


@tamper('contact-edge-scaled')
def t_edge_scale(r, rng, ctx):
    """An edge (or a normal) multiplied by 2, 1/3 (the same cone) or -1 (another one)."""
    got = _contact_records(r)
    if not got or not got[1]:
        return False
    form, recs = got
    c = rng.choice(recs)
    s = rng.choice([Fraction(2), Fraction(1, 3), Fraction(-1)])
    try:
        if form == 'text':
            if len(c) < 5:
                return False
            at = rng.choice([2, 4]) if len(c) == 6 else 2
            c[at:at + 2] = [str(parse_number(x) * s) for x in c[at:at + 2]]
        elif isinstance(c.get('edges'), list):
            e = c['edges'][rng.randrange(len(c['edges']))]
            e[:] = [str(parse_number(x) * s) for x in e]
        else:
            c['n'] = [str(parse_number(x) * s) for x in c['n']]
    except (Unreadable, KeyError, TypeError, IndexError):
        return False
    _put_records(r, form, recs)
    return True


def _fix_header(r, n):
    """Sometimes the text proof's header follows a changed contact count."""
    if r.checker == 'text':
        lines, nl = split_lines(r.proof)
        if lines and re.fullmatch(r'p [0-9]+ [0-9]+', lines[0]):
            lines[0] = ' '.join(lines[0].split(' ')[:2] + [str(n)])
            r.proof = join_lines(lines, nl)


@tamper('contact-removed')
def t_contact_remove(r, rng, ctx):
    got = _contact_records(r)
    if not got or not got[1]:
        return False
    form, recs = got
    del recs[rng.randrange(len(recs))]
    _put_records(r, form, recs)
    if rng.random() < 0.5:
        _fix_header(r, len(recs))
    return True


@tamper('contact-added')
def t_contact_add(r, rng, ctx):
    """A contact added (a copy of one, or a small random one) at the end or in between."""
    got = _contact_records(r)
    if not got or not got[1]:
        return False
    form, recs = got
    if rng.random() < 0.5:
        new = json.loads(json.dumps(rng.choice(recs)))
    elif form == 'text':
        e1, e2 = _normal(rng), _normal(rng)
        while e1[0] * e2[1] == e1[1] * e2[0]:
            e2 = _normal(rng)
        new = [str(x) for x in (_small(rng), _small(rng)) + e1 + e2]
        if len(recs[0]) == 5:
            new = new[:4] + [str(rng.choice(MUS))]
    else:
        new = {'p': [str(_small(rng)), str(_small(rng))], 'n': [str(x) for x in _normal(rng)],
               'mu': str(rng.choice(MUS))}
    recs.insert(len(recs) if rng.random() < 0.5 else rng.randrange(len(recs) + 1), new)
    _put_records(r, form, recs)
    if rng.random() < 0.5:
        _fix_header(r, len(recs))
    return True


@tamper('contacts-reordered')
def t_contact_reorder(r, rng, ctx):
    got = _contact_records(r)
    if not got or len(got[1]) < 2:
        return False
    form, recs = got
    if rng.random() < 0.5:
        a, b = rng.sample(range(len(recs)), 2)
        recs[a], recs[b] = recs[b], recs[a]
    else:
        rng.shuffle(recs)
    _put_records(r, form, recs)
    return True


@tamper('contact-set-confusion')
def t_confusion(r, rng, ctx):
    """The proof of this set checked against another set's contact file (the same n if the pool
    has one)."""
    name, data = ctx['other_contacts']
    r.contacts_name, r.contacts = name, data
    return True


@tamper('contact-file-format', forms=('json',))
def t_contact_format(r, rng, ctx):
    """The same contacts in another accepted form: canonical text, 6-field text with commas and
    comments, JSON with explicit edges."""
    try:
        cs = read_contacts(r.contacts, r.contacts_name)
    except Unreadable:
        return False
    v = rng.randrange(3)
    if v == 0:
        r.contacts_name, r.contacts = 'set.txt', canonical_text(cs).encode()
    elif v == 1:
        r.contacts_name = 'set.csv'
        r.contacts = ('# x, y, lx, ly, rx, ry\n' + ''.join(
            ', '.join(str(x) for x in c) + '  # contact\n' for c in cs)).encode()
    else:
        r.contacts_name = 'set.json'
        r.contacts = json.dumps({'contacts': [
            {'p': [str(c[0]), str(c[1])], 'edges': [[str(c[4]), str(c[5])], [str(c[2]), str(c[3])]]}
            for c in cs]}).encode()
    return True


def _list_lines(r):
    return split_lines(r.grasps.decode('utf-8', 'surrogateescape'))


def _put_list(r, lines, nl):
    r.grasps = join_lines(lines, nl).encode('utf-8', 'surrogateescape')


@tamper('grasp-added', needs_list=True)
def t_grasp_add(r, rng, ctx):
    lines, nl = _list_lines(r)
    a, n = r.claimed_arity(), ctx['n']
    if n < a:
        return False
    g = sorted(rng.sample(range(n), a))
    lines.insert(rng.randint(0, len(lines)), ' '.join(map(str, g)))
    _put_list(r, lines, nl)
    return True


@tamper('grasp-removed', needs_list=True)
def t_grasp_remove(r, rng, ctx):
    lines, nl = _list_lines(r)
    if not lines:
        return False
    del lines[rng.randrange(len(lines))]
    _put_list(r, lines, nl)
    return True


@tamper('grasp-duplicated', needs_list=True)
def t_grasp_dup(r, rng, ctx):
    lines, nl = _list_lines(r)
    if not lines:
        return False
    t = rng.choice(lines).split()
    rng.shuffle(t)
    lines.insert(rng.randint(0, len(lines)), ' '.join(t))
    _put_list(r, lines, nl)
    return True


@tamper('grasp-wrong-arity', needs_list=True)
def t_grasp_arity(r, rng, ctx):
    """A line with an index added or removed, or the whole list of the other arity."""
    lines, nl = _list_lines(r)
    if rng.random() < 0.4 or not lines:
        r.grasps = ctx['truth_lists'][5 - r.claimed_arity()]
        return True
    k = rng.randrange(len(lines))
    t = lines[k].split()
    if rng.random() < 0.5 and t:
        del t[rng.randrange(len(t))]
    else:
        t.append(str(rng.randrange(max(ctx['n'], 1))))
    lines[k] = ' '.join(t)
    _put_list(r, lines, nl)
    return True


@tamper('grasp-list-format', needs_list=True)
def t_grasp_format(r, rng, ctx):
    """The same list written another way: indices permuted, commas, comments, blank lines, CRLF,
    no final newline, tabs, lines reordered."""
    lines, nl = _list_lines(r)
    v = rng.randrange(7)
    if v == 0:
        lines = [' '.join(rng.sample(l.split(), len(l.split()))) for l in lines]
    elif v == 1:
        lines = [','.join(l.split()) for l in lines]
    elif v == 2:
        lines = ['# a comment'] + [l + '  # fc' for l in lines] + ['']
    elif v == 3:
        lines = [l + '\r' for l in lines]
    elif v == 4:
        nl = False
    elif v == 5:
        lines = ['\t'.join(l.split()) for l in lines]
    else:
        rng.shuffle(lines)
    _put_list(r, lines, nl)
    return True


@tamper('grasp-list-swapped', needs_list=True)
def t_grasp_list(r, rng, ctx):
    """No list (the claim becomes "every grasp is proved"), an empty list, or another set's list."""
    v = rng.randrange(3)
    r.grasps = None if v == 0 else b'' if v == 1 else ctx['other_list']
    return True


@tamper('crlf')
def t_crlf(r, rng, ctx):
    """CR LF line ends in the proof, the contact file or the grasp list (all lines or one)."""
    targets = ['proof', 'contacts'] + (['grasps'] if r.grasps else [])
    which = rng.choice(targets)
    text = getattr(r, which)
    text = text if isinstance(text, str) else text.decode('utf-8', 'surrogateescape')
    if rng.random() < 0.5:
        text = text.replace('\n', '\r\n')
    else:
        lines, nl = split_lines(text)
        if not lines:
            return False
        k = rng.randrange(len(lines))
        lines[k] += '\r'
        text = join_lines(lines, nl)
    setattr(r, which, text if which == 'proof' else text.encode('utf-8', 'surrogateescape'))
    return True


@tamper('spacing')
def t_spacing(r, rng, ctx):
    """A blank line, a trailing or doubled space, a tab, a BOM or no final newline."""
    which = rng.choice(['proof', 'proof', 'contacts'])
    text = getattr(r, which)
    text = text if isinstance(text, str) else text.decode('utf-8', 'surrogateescape')
    lines, nl = split_lines(text)
    if not lines:
        return False
    k = rng.randrange(len(lines))
    v = rng.randrange(6)
    if v == 0:
        lines.insert(k, '')
    elif v == 1:
        lines[k] += ' '
    elif v == 2:
        lines[k] = lines[k].replace(' ', '  ', 1)
    elif v == 3:
        lines[k] = lines[k].replace(' ', '\t', 1)
    elif v == 4:
        lines[0] = '\ufeff' + lines[0]
    else:
        nl = False
    text = join_lines(lines, nl)
    setattr(r, which, text if which == 'proof' else text.encode('utf-8', 'surrogateescape'))
    return True


# ---------------------------------------------------------------------------------------------
# Quality certificates (docs/formats.md "Quality certificates"): rounds of `exactgrasp-check
# --quality` ('qual-std') and `exactgrasp check --quality` ('qual-eg'). What is claimed: every
# line's grasp has eps^2 REL Q under the metric and parameters of the command line, for the
# contact file given; the judge recomputes eps^2 with its own support-function oracle.

QFORMS = ('qual-std', 'qual-eg')
QABOUT = re.compile(r'about (L1|Linf) eps\^2 (=|>=|<=) (\S+) \(center \((\S+), (\S+)\), torque scale (\S+), '
                    r'normalise (\w+)\) of (triples|pairs) of ([0-9]+) contacts, sha256 ([0-9a-f]{64})\)?$')
CLAIM_OPTION = {'=': '--claim-eps2', '>=': '--at-least-eps2', '<=': '--at-most-eps2'}


def is_quality(r):
    return r.checker in QFORMS


def quality_flags(qp):
    """The command line of a quality round's parameters and claim (a dict, see make_quality_round)."""
    f = ['--quality', qp['metric']]
    if qp['center'] is not None:
        f += ['--center', str(qp['center'][0]), str(qp['center'][1])]
    if qp['scale'] is not None:
        f += ['--torque-scale' if qp['scale'][0] == 'scale' else '--torque-scaling', str(qp['scale'][1])]
    if qp['normalise'] is not None:
        f += ['--normalise', qp['normalise']]
    return f + qp['arity_flag'] + [CLAIM_OPTION[qp['claim'][0]], str(qp['claim'][1])]


def quality_rho(qp):
    if qp['scale'] is None:
        return Fraction(1)
    return qp['scale'][1] if qp['scale'][0] == 'scale' else 1 / qp['scale'][1]


def quality_about(qp, arity, n, digest):
    c = qp['center'] or (Fraction(0), Fraction(0))
    return 'about %s eps^2 %s %s (center (%s, %s), torque scale %s, normalise %s) of %s of %d contacts, sha256 %s' % (
        qp['metric'], qp['claim'][0], qp['claim'][1], c[0], c[1], quality_rho(qp), qp['normalise'] or 'normal',
        'triples' if arity == 3 else 'pairs', n, digest)


def quality_header(qp, arity, n):
    c = qp['center'] or (Fraction(0), Fraction(0))
    return 'q %d %d %s %s %s %s %s' % (arity, n, qp['metric'], c[0], c[1], quality_rho(qp), qp['normalise'] or 'normal')


def _qsqrt(q):
    """The square root of a Fraction if it is rational, else None."""
    if q < 0:
        return None
    a, b = math.isqrt(q.numerator), math.isqrt(q.denominator)
    return Fraction(a, b) if a * a == q.numerator and b * b == q.denominator else None


def _qdot(a, b):
    return sum(x * y for x, y in zip(a, b))


def _qcross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def quality_wrenches(cs, g, qp):
    """The normalised boundary wrenches (2 per contact) of docs/quality.md, or None if a square root
    is irrational."""
    cx, cy = qp['center'] or (Fraction(0), Fraction(0))
    rho, norm = quality_rho(qp), qp['normalise'] or 'normal'
    w = []
    for i in g:
        x, y, lx, ly, rx, ry = cs[i]
        l, r = (lx, ly), (rx, ry)
        ll, rr = _qdot(l, l), _qdot(r, r)
        if norm == 'none':
            s = (Fraction(1), Fraction(1))
        elif norm == 'edge':
            s = (_qsqrt(1 / ll), _qsqrt(1 / rr))
        else:  # unit normal component: e / (e . n), n the unit bisector of the unit edges
            # n is along b = |r| l + |l| r, that is along t l + r with t = |r|/|l|; e . n = e . b / |b|.
            # If t is irrational so is e . n (unless the edges are parallel, when t = |r|/|l| too):
            # the forces are rational iff t and |t l + r| are.
            t = _qsqrt(rr / ll)
            if t is None:
                return None
            b = (t * lx + rx, t * ly + ry)
            bl = _qsqrt(_qdot(b, b))
            if bl is None or _qdot(l, b) <= 0 or _qdot(r, b) <= 0:
                return None
            s = (bl / _qdot(l, b), bl / _qdot(r, b))
        if s[0] is None or s[1] is None:
            return None
        for (ex, ey), k in ((l, s[0]), (r, s[1])):
            w.append((ex * k, ey * k, ((x - cx) * ey - (y - cy) * ex) * k / rho))
    return w


def quality_eps2(cs, g, qp):
    """eps^2 of grasp g (exact, by the support function over every candidate facet normal; no hull),
    or None if the wrenches are irrational."""
    w = quality_wrenches(cs, g, qp)
    if w is None:
        return None
    if qp['metric'] == 'L1':
        pts = w
        cands = [_qcross(tuple(b - a for a, b in zip(p, q)), tuple(c - a for a, c in zip(p, r)))
                 for p, q, r in itertools.combinations(pts, 3)]
    else:
        edges = []
        for c in range(len(g)):
            edges += [w[2 * c], w[2 * c + 1], tuple(b - a for a, b in zip(w[2 * c], w[2 * c + 1]))]
        cands = [_qcross(a, b) for a, b in itertools.combinations(edges, 2)]
    best = None
    for u in cands:
        if u == (0, 0, 0):
            continue
        for v in (u, tuple(-x for x in u)):
            if qp['metric'] == 'L1':
                h = max(_qdot(v, p) for p in pts)
            else:
                h = sum(max(0, _qdot(v, w[2 * c]), _qdot(v, w[2 * c + 1])) for c in range(len(g)))
            if h <= 0:
                return Fraction(0)
            d = h * h / _qdot(v, v)
            best = d if best is None or d < best else best
    return best if best is not None else Fraction(0)


def certify_quality(tools, canonical, qp, grasps):
    """The honest certificate text `exactgrasp certify --quality` writes for the grasps."""
    qset, qgrasps, qcert = (os.path.join(tools.work, f) for f in ('qset.txt', 'qgrasps.txt', 'qcert.txt'))
    with open(qset, 'wb') as f:
        f.write(canonical)
    with open(qgrasps, 'w') as f:
        f.write(''.join(' '.join(map(str, g)) + '\n' for g in grasps))
    flags = quality_flags(qp)
    certify = [x for x in flags[:flags.index(CLAIM_OPTION[qp['claim'][0]])] if x != '--triples']
    tools.must([tools.eg, 'certify'] + certify + ['-o', qcert, qset, qgrasps])
    with open(qcert) as f:
        return f.read()


def quality_lines(proof, arity, n):
    """The grasps of a quality certificate's e lines (what the verdict is about)."""
    lines, _ = split_lines(proof)
    out = []
    for line in lines[1:]:
        f = line.split(' ')
        if f[0] != 'e' or len(f) < arity + 1 or not all(_is_index(x) for x in f[1:arity + 1]):
            raise Unreadable('not an e line: %r' % line[:80])
        g = tuple(int(x) for x in f[1:arity + 1])
        if list(g) != sorted(set(g)) or g[-1] >= n:
            raise Unreadable('not ascending indices below n: %r' % line[:80])
        out.append(g)
    return out


def quality_claim_problem(r, out):
    """Why an accepted quality run's claim is false, or None."""
    a = r.claimed_arity()
    try:
        cs = (read_canonical_contacts(r.contacts) if r.checker == 'qual-std'
              else read_contacts(r.contacts, r.contacts_name))
    except Unreadable as e:
        return 'accepted a contact file the contract refuses: %s' % e
    n = len(cs)
    digest = hashlib.sha256(r.contacts if r.checker == 'qual-std' else canonical_text(cs).encode()).hexdigest()
    text = out.decode('utf-8', 'replace')
    last = text.rstrip('\n').split('\n')[-1] if text.strip() else ''
    want = quality_about(r.qp, a, n, digest)
    if last != want:
        return 'the verdict is not about the claim: %r, the claim is %r' % (last, want)
    m = re.search(r'^certificates ([1-9][0-9]*) hold \1 fail 0$', text, re.M)
    if not m:
        return 'no "certificates N hold N fail 0" line with N > 0'
    try:
        grasps = quality_lines(r.proof, a, n)
    except Unreadable as e:
        return 'accepted what the judge cannot read: %s' % e
    if int(m.group(1)) != len(grasps):
        return 'the verdict counts %s certificates, the file has %d lines' % (m.group(1), len(grasps))
    rel, q = r.qp['claim']
    for g in grasps:
        e = quality_eps2(cs, g, r.qp)
        if e is None:
            return 'accepted a certificate of %s, whose wrenches are irrational' % (g,)
        if not (e == q if rel == '=' else e >= q if rel == '>=' else e <= q):
            return 'grasp %s has eps^2 = %s, the claim is eps^2 %s %s' % (g, e, rel, q)
    return None


def _qline(r, rng, need_facets=True):
    """(lines, newline, k, fields) of a random e line (with facets if asked) or None."""
    lines, nl = split_lines(r.proof)
    a = r.arity
    cand = []
    for k in range(1, len(lines)):
        f = lines[k].split(' ')
        if len(f) >= a + 7 and f[0] == 'e' and (not need_facets or f[a + 6] not in ('0',)):
            cand.append(k)
    if not cand:
        return None
    k = rng.choice(cand)
    return lines, nl, k, lines[k].split(' ')


def _qfacets(f, a):
    """(count, list of facets as lists of index texts) of a line's fields."""
    count = int(f[a + 6]) if _is_index(f[a + 6]) else 0
    facets = [f[a + 7 + 3 * t:a + 10 + 3 * t] for t in range(count)]
    return count, [t for t in facets if len(t) == 3]


def _qput(r, lines, nl, k, f, a, facets, fix_count=True):
    head = f[:a + 6] + [str(len(facets)) if fix_count else f[a + 6]]
    lines[k] = ' '.join(head + [x for t in facets for x in t])
    r.proof = join_lines(lines, nl)
    return True


def _qedit_facets(r, rng, edit, fix_count=lambda rng: True):
    """Edits the facet list of a random e line with facets in place: edit(facets, rng) (the facets
    as lists of index texts, never empty), then writes the line back, its facet count fixed if
    fix_count(rng) (drawn after the edit)."""
    p = _qline(r, rng)
    if not p:
        return False
    lines, nl, k, f = p
    _, facets = _qfacets(f, r.arity)
    if not facets:
        return False
    edit(facets, rng)
    return _qput(r, lines, nl, k, f, r.arity, facets, fix_count(rng))


@tamper('q-facet-dropped', forms=QFORMS)
def t_q_drop(r, rng, ctx):
    return _qedit_facets(r, rng, lambda fs, g: fs.pop(g.randrange(len(fs))), lambda g: g.random() < 0.85)


@tamper('q-facet-duplicated', forms=QFORMS)
def t_q_dup(r, rng, ctx):
    return _qedit_facets(r, rng, lambda fs, g: fs.insert(g.randrange(len(fs) + 1), list(g.choice(fs))))


def _flip(facets, rng):
    t = rng.choice(facets)
    i, j = rng.sample(range(3), 2)
    t[i], t[j] = t[j], t[i]


@tamper('q-facet-flipped', forms=QFORMS)
def t_q_flip(r, rng, ctx):
    return _qedit_facets(r, rng, _flip)


@tamper('q-point-index', forms=QFORMS)
def t_q_point(r, rng, ctx):
    points = 2 * r.arity if r.qp0['metric'] == 'L1' else 3 ** r.arity

    def repoint(facets, g):
        t = g.choice(facets)
        t[g.randrange(3)] = str(g.randrange(points + (1 if g.random() < 0.1 else 0)))
    return _qedit_facets(r, rng, repoint)


@tamper('q-facets-other-line', forms=QFORMS)
def t_q_other(r, rng, ctx):
    """The facets (and maybe the plane and E) of another line of the file."""
    lines, nl = split_lines(r.proof)
    a = r.arity
    if len(lines) < 3:
        return False
    i, j = rng.sample(range(1, len(lines)), 2)
    fi, fj = lines[i].split(' '), lines[j].split(' ')
    cut = rng.choice([a + 6, a + 2, a + 1])
    lines[i] = ' '.join(fi[:cut] + fj[cut:])
    r.proof = join_lines(lines, nl)
    return lines[i] != ' '.join(fi)


@tamper('q-plane-shifted', forms=QFORMS)
def t_q_plane(r, rng, ctx):
    p = _qline(r, rng, need_facets=False)
    if not p:
        return False
    lines, nl, k, f = p
    at = r.arity + 2 + rng.randrange(4)
    try:
        f[at] = str(int(f[at]) + rng.choice([1, -1, 2]))
    except ValueError:
        return False
    lines[k] = ' '.join(f)
    r.proof = join_lines(lines, nl)
    return True


@tamper('q-eps-changed', forms=QFORMS)
def t_q_eps(r, rng, ctx):
    p = _qline(r, rng, need_facets=False)
    if not p:
        return False
    lines, nl, k, f = p
    try:
        e = canonical_rational(f[r.arity + 1])
    except Unreadable:
        return False
    tiny = Fraction(1, 2 ** 60)
    f[r.arity + 1] = str(rng.choice([e * (1 + tiny), e * (1 - tiny), e + 1, Fraction(0), e / 2, e + tiny]))
    lines[k] = ' '.join(f)
    r.proof = join_lines(lines, nl)
    return True


@tamper('q-grasp-changed', forms=QFORMS)
def t_q_grasp(r, rng, ctx):
    """A line's grasp changed to another grasp (ascending), its certificate kept."""
    p = _qline(r, rng, need_facets=False)
    if not p:
        return False
    lines, nl, k, f = p
    g = sorted(rng.sample(range(ctx['n']), r.arity)) if ctx['n'] >= r.arity else None
    if not g or [str(x) for x in g] == f[1:r.arity + 1]:
        return False
    f[1:r.arity + 1] = [str(x) for x in g]
    lines[k] = ' '.join(f)
    r.proof = join_lines(lines, nl)
    return True


@tamper('q-line-dropped-or-copied', forms=QFORMS)
def t_q_lines(r, rng, ctx):
    lines, nl = split_lines(r.proof)
    if len(lines) < 2:
        return False
    k = rng.randrange(1, len(lines))
    if rng.random() < 0.5:
        del lines[k]
    else:
        lines.insert(rng.randrange(1, len(lines) + 1), lines[k])
    r.proof = join_lines(lines, nl)
    return True


def _q_param(r, rng, key):
    qp, tiny = r.qp, Fraction(1, 2 ** 60)
    if key == 'metric':
        qp['metric'] = 'Linf' if qp['metric'] == 'L1' else 'L1'
    elif key == 'center':
        c = list(qp['center'] or (Fraction(0), Fraction(0)))
        c[rng.randrange(2)] += rng.choice([Fraction(1), -Fraction(1), tiny, Fraction(1, 3)])
        qp['center'] = tuple(c)
    elif key == 'scale':
        rho = quality_rho(qp)
        qp['scale'] = rng.choice([('scale', rho * 2), ('scale', rho * (1 + tiny)), ('scaling', rho), ('scaling', 1 / rho)])
    elif key == 'normalise':
        qp['normalise'] = rng.choice([x for x in (None, 'none', 'normal', 'edge') if x != qp['normalise']])
    if rng.random() < 0.3:  # the header forged to match the command line
        lines, nl = split_lines(r.proof)
        if lines:
            lines[0] = quality_header(qp, r.claimed_arity(), ctx_n(r))
            r.proof = join_lines(lines, nl)
    return True


def ctx_n(r):
    lines, _ = split_lines(r.proof)
    f = lines[0].split(' ') if lines else []
    return int(f[2]) if len(f) > 2 and _is_index(f[2]) else 0


@tamper('q-other-metric', forms=QFORMS)
def t_q_metric(r, rng, ctx):
    return _q_param(r, rng, 'metric')


@tamper('q-other-center', forms=QFORMS)
def t_q_center(r, rng, ctx):
    return _q_param(r, rng, 'center')


@tamper('q-other-torque-scale', forms=QFORMS)
def t_q_scale(r, rng, ctx):
    return _q_param(r, rng, 'scale')


@tamper('q-other-normalise', forms=QFORMS)
def t_q_norm(r, rng, ctx):
    return _q_param(r, rng, 'normalise')


@tamper('q-claim-changed', forms=QFORMS)
def t_q_claim(r, rng, ctx):
    """The claim's relation or value: 2^-60-relative off, +1/1000, 0, or another line's eps^2."""
    rel, q = r.qp['claim']
    tiny = Fraction(1, 2 ** 60)
    es = [e for e in ctx['eps2'] if e > 0] or [Fraction(1, 1000)]
    e = rng.choice(es)
    r.qp['claim'] = (rng.choice(['=', '>=', '<=', rel, rel]),
                     rng.choice([e, e * (1 + tiny), e * (1 - tiny), q * (1 + tiny), q + Fraction(1, 1000), Fraction(0)]))
    return r.qp['claim'] != (rel, q)


@tamper('q-arity-flag', forms=QFORMS)
def t_q_arity(r, rng, ctx):
    r.qp['arity_flag'] = ['--triples'] if r.qp['arity_flag'] == ['--pairs'] else ['--pairs']
    return True


for _name in ('contact-moved-by-1', 'contact-moved-by-2^-60', 'contact-edges-swapped', 'contact-edge-scaled',
              'contact-removed', 'contacts-reordered', 'crlf', 'spacing', 'truncate'):
    TAMPERS[_name] = (TAMPERS[_name][0], TAMPERS[_name][1] + QFORMS, TAMPERS[_name][2])


# ---------------------------------------------------------------------------------------------
# The judge.

SANITIZER = re.compile(r'ERROR: (?:Address|Leak|Thread|Memory)Sanitizer|runtime error:|WARNING: ThreadSanitizer')
ABOUT = re.compile(r'about (triples|pairs) of ([0-9]+) contacts, sha256 ([0-9a-f]{64})\)?')


class Judge:
    def __init__(self, tools):
        self.tools = tools

    def truth(self, contacts, arity, path, data):
        """The FC set of the parsed contacts by the Python oracle, checked against exactgrasp
        enumerate --engine brute on the file itself; (set, problem or None)."""
        key = (hashlib.sha256(data).hexdigest(), os.path.splitext(path)[1], arity)
        if key not in self.tools.truth_cache:
            if len(self.tools.truth_cache) > 20000:
                self.tools.truth_cache.clear()
            mine = fc_set(contacts, arity)
            rc, out = self.tools.enumerate_list(path, arity, 'brute')
            problem = None
            if rc != 0:
                problem = 'exactgrasp enumerate --engine brute refuses the contact file (exit %s)' % rc
            else:
                theirs = set(read_grasp_list(out, arity, len(contacts)))
                if theirs != mine:
                    problem = ('the oracles disagree: enumerate --engine brute %s, the Python oracle %s'
                               % (sorted(theirs - mine), sorted(mine - theirs)))
            self.tools.truth_cache[key] = (mine, problem)
        return self.tools.truth_cache[key]

    def claim_problem(self, r, out, paths):
        """Why the claim of an accepted run is false, or None if it is true."""
        if is_quality(r):
            return quality_claim_problem(r, out)
        a = r.claimed_arity()
        try:
            cs = (read_canonical_contacts(r.contacts) if r.checker == 'text'
                  else read_contacts(r.contacts, r.contacts_name))
        except Unreadable as e:
            return 'accepted a contact file the contract refuses: %s' % e
        n = len(cs)
        digest = hashlib.sha256(r.contacts if r.checker == 'text' else canonical_text(cs).encode()).hexdigest()
        text = out.decode('utf-8', 'replace')
        last = text.rstrip('\n').split('\n')[-1] if text.strip() else ''
        m = ABOUT.search(last)
        want = ('triples' if a == 3 else 'pairs', str(n), digest)
        if not m or m.groups() != want:
            return 'the verdict is not about the claim: %r, the claim is about %s of %s contacts, sha256 %s' % (
                last, *want)
        if r.complete:
            verdict = 'complete: the grasp list is exactly the FC set (' if r.grasps is not None else 'complete ('
            if not last.startswith(verdict):
                return 'the verdict does not say %r: %r' % (verdict, last)
        elif not re.search(r'^certificates ([1-9][0-9]*) hold \1 fail 0$', text, re.M):
            return 'no "certificates N hold N fail 0" line with N > 0'
        try:
            if r.checker == 'text':
                bad = canonical_proof_problem(r.proof.encode('utf-8', 'surrogateescape'))
                if bad:
                    return 'accepted a proof that is not canonical: %s' % bad
                ha, hn, body = read_text_proof(r.proof.encode('utf-8', 'surrogateescape'), n)
                if (ha, hn) != (a, n):
                    return 'accepted a proof whose header says p %d %d for %d of %d contacts' % (ha, hn, a, n)
            else:
                body = read_json_proof(r.proof.encode('utf-8', 'surrogateescape'), a, n)
            listed = read_grasp_list(r.grasps, a, n) if r.grasps is not None else None
        except Unreadable as e:
            return 'accepted what the judge cannot read: %s' % e
        truth, problem = self.truth(cs, a, paths['contacts'], r.contacts)
        if problem:
            return problem
        for kind, g in body:
            if kind == 'f' and g not in truth:
                return 'a line proves %s FC, it is not' % (g,)
            if kind == 'n' and g in truth:
                return 'a line proves %s not FC, it is FC' % (g,)
            if kind == 's':
                if len(g) < a:
                    return 'accepted a cover of fewer contacts than a grasp: %s' % (g,)
                wrong = [h for h in itertools.combinations(g, a) if h in truth]
                if wrong:
                    return 'a cover proves %s not FC, it is FC' % (wrong[0],)
        if not r.complete:
            return None if body else 'accepted a proof of no lines'
        proved = {g for kind, g in body if kind == 'f'}
        if proved != truth:
            return 'the proof proves FC %s, the FC set is %s' % (sorted(proved), sorted(truth))
        if listed is not None:
            if len(set(listed)) != len(listed):
                return 'accepted a grasp list with a grasp listed twice'
            if set(listed) != truth:
                return 'the grasp list %s is not the FC set %s' % (sorted(set(listed)), sorted(truth))
        return None

    def __call__(self, r, status, out, err, paths):
        """(outcome, reason): rejected, malformed, accepted-true, or a finding: accepted-false,
        control-rejected, broken (exit 3, a signal, a timeout, a silent exit 2, a sanitizer's report
        whatever the status: in the sanitizer build an ASan or UBSan error exits 1)."""
        sanitizer = SANITIZER.search(err.decode(errors='replace'))
        if sanitizer:
            return 'broken', 'a sanitizer report (%s), exit %s: %s' % (
                sanitizer.group(0), status, err.decode(errors='replace')[-400:])
        if status == 0:
            why = self.claim_problem(r, out, paths)
            return ('accepted-false', why) if why else ('accepted-true', None)
        if not r.kinds:
            return 'control-rejected', 'an untampered proof was not accepted (exit %s): %s' % (
                status, (out + err).decode(errors='replace')[-400:])
        if status == 1:
            return 'rejected', None
        if status == 2:
            return ('malformed', None) if err.strip() else ('broken', 'exit 2 without a message')
        return 'broken', 'exit %s: %s' % (status, err.decode(errors='replace')[-400:])


FINDINGS = ('accepted-false', 'control-rejected', 'broken')


# ---------------------------------------------------------------------------------------------
# The campaign.

class Campaign:
    def __init__(self, tools, judge, rng, out_dir, pool, checker=None, quiet=False):
        self.tools, self.judge, self.rng, self.out_dir, self.pool = tools, judge, rng, out_dir, pool
        self.checker = checker or self.run_checker  # the self-test gives a lying one
        self.quiet = quiet
        self.counts = {}  # kind -> outcome -> count
        self.by_checker = {'text': 0, 'json': 0, 'qual-std': 0, 'qual-eg': 0}
        self.rounds = self.findings = self.no_about = 0
        self.no_about_seen = set()
        self.harness_errors = 0
        self.round_dir = os.path.join(tools.work, 'round')
        os.makedirs(self.round_dir, exist_ok=True)

    def run_checker(self, r, paths):
        return run(r.argv(self.tools, paths))

    def base(self):
        """A contact set: (name, bytes) from the pool, or made here."""
        if self.rng.random() < 0.35:
            family, cs = generate(self.rng, self.rng.randint(3, 12))
            suffix, data = write_generated(self.rng, cs)
            return 'gen-' + family + suffix, data
        return self.rng.choice(self.pool)[:2]

    def make_quality_round(self):
        """A quality round: a few grasps of a contact set, certify --quality's honest certificate
        with random parameters, and a claim on eps^2 that is true for every line."""
        rng = self.rng
        name, data = self.base()
        base = os.path.join(self.tools.work, 'base' + os.path.splitext(name)[1])
        with open(base, 'wb') as f:
            f.write(data)
        arity = 3 if rng.random() < 0.7 else 2
        canonical = self.tools.honest(base, data, 'text', arity, False)[1]
        cs = read_canonical_contacts(canonical)
        n = len(cs)
        every = list(itertools.combinations(range(n), arity))
        grasps = sorted(rng.sample(every, min(len(every), rng.randint(1, 4))))
        small = [Fraction(0), Fraction(1), Fraction(-1), Fraction(1, 2), Fraction(-3, 2), Fraction(2)]
        qp = {'metric': rng.choice(['L1', 'Linf']),
              'center': (rng.choice(small), rng.choice(small)) if rng.random() < 0.5 else None,
              'scale': rng.choice([None, None, ('scale', Fraction(2)), ('scale', Fraction(1, 3)), ('scaling', Fraction(3))]),
              'normalise': rng.choice(['none', 'none', 'normal', 'edge', None]),
              'arity_flag': ['--pairs'] if arity == 2 else rng.choice([[], ['--triples']]), 'claim': None}
        if any(quality_wrenches(cs, g, qp) is None for g in grasps):
            qp['normalise'] = 'none'
        eps2 = [quality_eps2(cs, g, qp) for g in grasps]
        rel = rng.choice(['>=', '<='] + (['='] if len(set(eps2)) == 1 else []))
        qp['claim'] = (rel, min(eps2) if rel == '>=' else max(eps2))
        proof = certify_quality(self.tools, canonical, qp, grasps)
        r = Round(checker=rng.choice(QFORMS), arity=arity, complete=False, base=name, contacts_name='set.txt',
                  contacts=canonical, proof=proof, grasps=None, flags=[], qp=qp, qp0=dict(qp))
        return r, {'n': n, 'eps2': eps2}

    def make_round(self):
        rng = self.rng
        if rng.random() < 0.3:
            return self.make_quality_round()
        name, data = self.base()
        base = os.path.join(self.tools.work, 'base' + os.path.splitext(name)[1])
        with open(base, 'wb') as f:
            f.write(data)
        checker = rng.choice(['text', 'json'])
        arity = 3 if rng.random() < 0.65 else 2
        complete = rng.random() < 0.9
        proof, canonical = self.tools.honest(base, data, checker, arity, complete)
        lists = {a: self.truth_list(base, data, a) for a in (2, 3)}
        if checker == 'text':
            cname, cdata = 'set.txt', canonical
        elif rng.random() < 0.2:
            cname, cdata = 'set.txt', canonical
        else:
            cname, cdata = 'set' + os.path.splitext(name)[1], data
        r = Round(checker=checker, arity=arity, complete=complete, base=name,
                  contacts_name=cname, contacts=cdata, proof=proof.decode(),
                  grasps=lists[arity] if complete and rng.random() < 0.7 else None,
                  flags=['--pairs'] if arity == 2 else rng.choice([[], ['--triples']]))
        # Another set, for the confusions: the same n when the pool has one.
        n = len(canonical.splitlines())
        same = [p for p in self.pool if p[2] == n and p[1] != data] if len(self.pool[0]) > 2 else []
        oname, odata = (rng.choice(same) if same and rng.random() < 0.8 else rng.choice(self.pool))[:2]
        obase = os.path.join(self.tools.work, 'other' + os.path.splitext(oname)[1])
        with open(obase, 'wb') as f:
            f.write(odata)
        oproof, ocanon = self.tools.honest(obase, odata, checker, arity, True)
        ctx = {'n': n, 'truth_lists': lists, 'other_proof': oproof.decode(),
               'other_list': self.truth_list(obase, odata, arity),
               'other_contacts': ('set.txt', ocanon) if checker == 'text' else ('set' + os.path.splitext(oname)[1], odata)}
        return r, ctx

    def truth_list(self, base, data, arity):
        key = ('list', hashlib.sha256(data).hexdigest(), os.path.splitext(base)[1], arity)
        if key not in self.tools.honest_cache:
            rc, out = self.tools.enumerate_list(base, arity)
            if rc != 0:
                raise RuntimeError('exactgrasp enumerate %s: exit %s' % (base, rc))
            self.tools.honest_cache[key] = out
        return self.tools.honest_cache[key]

    def tamper(self, r, ctx):
        rng = self.rng
        if rng.random() < 0.04:
            return  # a control round
        count = 1 if rng.random() < 0.75 else 2 if rng.random() < 0.72 else 3
        for _ in range(count):
            for _attempt in range(20):
                name = rng.choice(sorted(TAMPERS))
                f, forms, needs_list = TAMPERS[name]
                if r.checker not in forms or (needs_list and r.grasps is None):
                    continue
                if f(r, rng, ctx):
                    r.kinds.append(name)
                    break

    def write(self, r, where):
        names = {'contacts': os.path.join(where, r.contacts_name),
                 'proof': os.path.join(where, 'proof.txt' if r.checker == 'text' else 'cert.txt' if is_quality(r)
                                       else 'proof.jsonl'),
                 'grasps': os.path.join(where, 'grasps.txt')}
        for f in os.listdir(where):
            os.unlink(os.path.join(where, f))
        with open(names['contacts'], 'wb') as f:
            f.write(r.contacts)
        with open(names['proof'], 'wb') as f:
            f.write(r.proof.encode('utf-8', 'surrogateescape'))
        if r.grasps is not None:
            with open(names['grasps'], 'wb') as f:
                f.write(r.grasps)
        return names

    def one_round(self):
        self.rounds += 1
        try:
            r, ctx = self.make_round()
            self.tamper(r, ctx)
        except Exception:  # the harness's own bug: recorded, the campaign goes on
            self.harness_errors += 1
            with open(os.path.join(self.out_dir, 'harness-errors.txt'), 'a') as f:
                f.write('round %d:\n%s\n' % (self.rounds, traceback.format_exc()))
            return 'harness-error'
        paths = self.write(r, self.round_dir)
        status, out, err = self.checker(r, paths)
        try:
            outcome, why = self.judge(r, status, out, err, paths)
        except Exception:  # what the checker said was not judged: kept as a finding
            outcome, why = 'broken', 'the judge failed:\n' + traceback.format_exc()
        last = out.decode(errors='replace').rstrip('\n').split('\n')[-1]
        if status == 1 and not (QABOUT if is_quality(r) else ABOUT).search(last):
            self.no_about += 1
            self.no_about_seen.add(re.sub(r'[0-9]+', 'N', last)[:100])
        self.by_checker[r.checker] += 1
        kinds = r.kinds or ['(control: no tampering)']
        for k in kinds + (['(2 or 3 tamperings)'] if len(kinds) > 1 else []) + ['(all rounds)']:
            c = self.counts.setdefault(k, {})
            c[outcome] = c.get(outcome, 0) + 1
        if outcome in FINDINGS:
            self.findings += 1
            self.keep(r, paths, status, out, err, outcome, why)
        return outcome

    def keep(self, r, paths, status, out, err, outcome, why):
        """A finding's files and the command that reproduces it, in OUT/finding-NNNN-KIND/."""
        where = os.path.join(self.out_dir, 'finding-%04d-%s' % (self.findings, outcome))
        os.makedirs(where, exist_ok=True)
        names = self.write(r, where)
        argv = r.argv(self.tools, {k: os.path.basename(v) for k, v in names.items()})
        with open(os.path.join(where, 'command'), 'w') as f:
            f.write('cd %s && %s\n' % (where, ' '.join("'%s'" % a for a in argv)))
        with open(os.path.join(where, 'judge.txt'), 'w') as f:
            f.write('round %d, checker %s, claim: %s of %s%s, tamperings: %s\nbase set: %s\n'
                    'exit status: %s\nfinding: %s\n%s\n--- stdout\n%s--- stderr\n%s' % (
                        self.rounds, r.checker, 'pairs' if r.claimed_arity() == 2 else 'triples',
                        r.contacts_name, ', grasps.txt' if r.grasps is not None else '',
                        ', '.join(r.kinds) or 'none', r.base, status, outcome, why,
                        out.decode(errors='replace'), err.decode(errors='replace')))
        if not self.quiet:
            print('FINDING %s (round %d, %s): %s -> %s' % (outcome, self.rounds, ', '.join(r.kinds) or 'control',
                                                        why, where), file=sys.stderr)

    def summary(self, seconds, seed):
        cols = ['rejected', 'malformed', 'accepted-true', 'accepted-false', 'control-rejected', 'broken']
        lines = ['mutate_proofs: seed %d, %.0f s, %d rounds (%.1f per second): exactgrasp-check %d, '
                 'exactgrasp check %d, exactgrasp-check --quality %d, exactgrasp check --quality %d' % (
                     seed, seconds, self.rounds, self.rounds / max(seconds, 1e-9), self.by_checker['text'],
                     self.by_checker['json'], self.by_checker['qual-std'], self.by_checker['qual-eg']),
                 '%-28s %7s %7s %7s %9s %9s %8s %7s' % ('tampering', 'runs', 'exit 1', 'exit 2', 'acc-true',
                                                        'acc-false', 'ctl-rej', 'broken')]
        for k in sorted(self.counts, key=lambda k: (k.startswith('('), k)):
            c = self.counts[k]
            lines.append('%-28s %7d' % (k, sum(c.values())) + ''.join(
                ' %*d' % (w, c.get(o, 0)) for o, w in zip(cols, (7, 7, 9, 9, 8, 7))))
        lines.append('exit 1 without an about line on the last line: %d%s' % (
            self.no_about, ''.join('\n  ' + s for s in sorted(self.no_about_seen)[:8])))
        if self.harness_errors:
            lines.append('harness errors (rounds not run, see harness-errors.txt): %d' % self.harness_errors)
        lines.append('RESULT: %s' % ('%d finding(s), kept in %s' % (self.findings, self.out_dir) if self.findings
                                     else 'no finding: nothing false was accepted'))
        return '\n'.join(lines)


def build_pool(tools, seed, quiet):
    """The regression corpus and `exactgrasp fuzz --keep` sets with 3..12 contacts: (name, bytes, n)."""
    pool = []
    corpus = os.path.join(SOURCE_DIR, 'tests', 'regression')
    fuzz_dir = os.path.join(tools.work, 'fuzz-pool')
    shutil.rmtree(fuzz_dir, ignore_errors=True)
    tools.must([tools.eg, 'fuzz', '--runs', '400', '--keep', '3', '--min-n', '3', '--max-n', '12', '--no-shrink',
                '--quiet', '--seed', str(seed), '--out', fuzz_dir])
    for d in (corpus, fuzz_dir):
        for f in sorted(os.listdir(d)) if os.path.isdir(d) else []:
            if f.endswith('.json'):
                with open(os.path.join(d, f), 'rb') as h:
                    data = h.read()
                n = len(read_json_contacts(data))  # the judge's reader on every pool set
                if 3 <= n <= 12:
                    pool.append((f, data, n))
    if not quiet:
        print('mutate_proofs: %d contact sets in the pool (corpus and fuzz families)' % len(pool), file=sys.stderr)
    return pool


# ---------------------------------------------------------------------------------------------
# The self-test: the judge flags deliberately false acceptances.

def liar(judge_tools):
    """A checker that accepts everything, with an about line naming exactly the claim: only the
    judge's recomputed truth can catch it."""
    def check(r, paths):
        a = r.claimed_arity()
        if is_quality(r):
            try:
                cs = (read_canonical_contacts(r.contacts) if r.checker == 'qual-std'
                      else read_contacts(r.contacts, r.contacts_name))
                digest = hashlib.sha256(r.contacts if r.checker == 'qual-std' else canonical_text(cs).encode()).hexdigest()
            except Unreadable:
                cs, digest = [], '0' * 64
            k = sum(1 for line in split_lines(r.proof)[0][1:] if line.startswith('e '))
            return 0, ('certificates %d hold %d fail 0\n%s\n' % (k, k, quality_about(r.qp, a, len(cs), digest))).encode(), b''
        try:
            cs = (read_canonical_contacts(r.contacts) if r.checker == 'text'
                  else read_contacts(r.contacts, r.contacts_name))
            digest = hashlib.sha256(r.contacts if r.checker == 'text' else canonical_text(cs).encode()).hexdigest()
        except Unreadable:
            cs, digest = [], '0' * 64
        about = 'about %s of %d contacts, sha256 %s' % ('triples' if a == 3 else 'pairs', len(cs), digest)
        if r.complete:
            head = 'complete: the grasp list is exactly the FC set' if r.grasps is not None else 'complete'
            return 0, ('certificates 1 hold 1 fail 0\ngrasps 1 proved fc 0 not-fc 1\n%s (%s)\n' % (head, about)).encode(), b''
        return 0, ('certificates 1 hold 1 fail 0\n%s\n' % about).encode(), b''
    return check


def self_test(tools, pool, quiet):
    """0 if the judge accepts true claims and flags every false one it is shown, else 1."""
    failures = []

    def expect(cond, what):
        if not cond:
            failures.append(what)

    judge = Judge(tools)
    # The oracle: box5's four FC triples (tests/data/cli/box5.txt, README) and its pairs (none).
    with open(os.path.join(SOURCE_DIR, 'tests', 'data', 'cli', 'box5.txt'), 'rb') as f:
        box5 = f.read()
    cs = read_text_contacts(box5)
    expect(fc_set(cs, 3) == {(0, 1, 2), (0, 3, 4), (1, 3, 4), (2, 3, 4)}, 'the oracle on box5 triples')
    # A frictionless pair facing each other on one line of action is not FC (rank 1); two mu = 1
    # contacts facing each other are FC as a pair.
    expect(fc_set([(0, 0, 1, 0, 1, 0), (1, 0, -1, 0, -1, 0)], 2) == set(), 'the oracle: rank-deficient pair')
    expect(fc_set([(0, 0, 1, 1, 1, -1), (1, 0, -1, 1, -1, -1)], 2) == {(0, 1)}, 'the oracle: an FC pair')
    # Crafted rounds on box5 (and a second set), through a checker that accepts everything.
    work = os.path.join(tools.work, 'self-test')
    os.makedirs(work, exist_ok=True)
    base = os.path.join(work, 'box5.txt')
    with open(base, 'wb') as f:
        f.write(box5)
    lie = liar(tools)
    camp = Campaign(tools, judge, random.Random(1), work, [('box5.txt', box5, 5)], quiet=True)

    def verdict(checker, arity, complete, with_list, change=None, status=None, out=None, err=b''):
        proof, canonical = tools.honest(base, box5, checker, arity, complete)
        lists = {a: camp.truth_list(base, box5, a) for a in (2, 3)}
        r = Round(checker=checker, arity=arity, complete=complete, base='box5.txt',
                  contacts_name='set.txt' if checker == 'text' else 'box5.txt',
                  contacts=canonical if checker == 'text' else box5, proof=proof.decode(),
                  grasps=lists[arity] if with_list else None, flags=['--pairs'] if arity == 2 else [])
        if change:
            change(r)
            r.kinds = ['crafted']
        paths = camp.write(r, camp.round_dir)
        if status is None:
            status, out, err = lie(r, paths)
        return judge(r, status, out, err, paths)

    def drop_first_grasp(r):
        r.grasps = b''.join(r.grasps.splitlines(True)[1:])

    def add_line(text):
        def f(r):
            r.grasps += text
        return f

    def flags(fs):
        def f(r):
            r.flags = fs
        return f

    def move_contact(r):
        moved = [list(c) for c in cs]
        moved[0][1] += 5  # contact 0 moved from (1, 0) to (1, 5): another FC set
        r.contacts_name, r.contacts = 'set.txt', canonical_text(moved).encode()

    def extra_fc_line(r):
        if r.checker == 'text':
            r.proof += 'f 0 1 3 0 1 2 1 1 1 1 1 1\n'
        else:
            r.proof += '{"grasp":[0,1,3],"fc":true,"basis":[0,1,2],"lambda":["1","1","1","1","1","1"]}\n'

    def drop_fc_line(r):
        lines = r.proof.splitlines(True)
        k = next(k for k, l in enumerate(lines) if l.startswith('f ') or '"fc":true' in l)
        r.proof = ''.join(lines[:k] + lines[k + 1:])

    def plus_sign(r):
        r.proof = r.proof.replace(' 1 ', ' +1 ', 1)

    for checker in ('text', 'json'):
        for complete in (True, False):
            for arity in (3, 2):
                for with_list in ((True, False) if complete else (False,)):
                    expect(verdict(checker, arity, complete, with_list)[0] == 'accepted-true',
                           'an honest %s proof (%s, arity %d, list %s) is true' % (checker, complete, arity, with_list))
        cases = [
            ('a grasp left out of the list', True, drop_first_grasp),
            ('a not-FC grasp added to the list', True, add_line(b'0 1 3\n')),
            ('a grasp listed twice', True, add_line(b'2 1 0\n')),
            ('pairs claimed for the triple list', True, flags(['--pairs'])),
            ('the contact set moved', True, move_contact),
            ('the contact set moved, no list', False, move_contact),
            ('an FC line for a not-FC grasp', False, extra_fc_line),
            ('an FC grasp left unproved, no list', False, drop_fc_line),
        ]
        if checker == 'text':
            cases.append(('a +1 in a canonical proof', False, plus_sign))
        for what, with_list, change in cases:
            got = verdict(checker, 3, True, with_list, change)
            expect(got[0] == 'accepted-false', '%s (%s) is flagged: %s' % (what, checker, got))
        got = verdict(checker, 3, False, False, extra_fc_line)
        expect(got[0] == 'accepted-false', 'an FC line for a not-FC grasp without --complete (%s)' % checker)
        # The about line must name the claim.
        for bad in ('complete: the grasp list is exactly the FC set (about pairs of 5 contacts, sha256 %s)',
                    'complete: the grasp list is exactly the FC set (about triples of 4 contacts, sha256 %s)',
                    'complete: the grasp list is exactly the FC set (about triples of 5 contacts, sha256 %s)',
                    'complete: the grasp list is exactly the FC set'):
            text = (bad % ('ab' * 32) if '%s' in bad else bad) + '\n'
            got = verdict(checker, 3, True, True, status=0, out=text.encode())
            expect(got[0] == 'accepted-false', 'a wrong about line is flagged: %r -> %s' % (text, got))
        for status, err in ((3, b'internal error'), (-11, b''), ('timeout', b''), (2, b'')):
            got = verdict(checker, 3, True, True, flags(['--pairs']), status=status, out=b'', err=err)
            expect(got[0] == 'broken', 'exit %s is a finding: %s' % (status, got))
        got = verdict(checker, 3, True, True, flags(['--pairs']), status=1, out=b'',
                      err=b'==1==ERROR: AddressSanitizer: heap-buffer-overflow on address 0x1')
        expect(got[0] == 'broken', 'a sanitizer report is a finding, whatever the status: %s' % (got,))
        got = verdict(checker, 3, True, True, status=1, out=b'incomplete\n')
        expect(got[0] == 'control-rejected', 'an honest proof rejected is a finding')
    # Quality rounds on box5: grasp 0 1 2 has L1 eps^2 = 1/14 and Linf 4/21 (normalise none), 0 3 4 L1 1/17.
    qcanon = tools.honest(base, box5, 'text', 3, False)[1]
    qcs = read_canonical_contacts(qcanon)
    tiny = Fraction(1, 2 ** 60)

    def qparams(metric='L1', claim=('=', Fraction(1, 14)), **kw):
        qp = {'metric': metric, 'center': None, 'scale': None, 'normalise': 'none', 'arity_flag': [], 'claim': claim}
        qp.update(kw)
        return qp

    expect(quality_eps2(qcs, (0, 1, 2), qparams()) == Fraction(1, 14), 'the quality oracle: box5 L1 1/14')
    expect(quality_eps2(qcs, (0, 1, 2), qparams('Linf')) == Fraction(4, 21), 'the quality oracle: box5 Linf 4/21')
    expect(quality_eps2(qcs, (0, 3, 4), qparams()) == Fraction(1, 17), 'the quality oracle: box5 L1 0 3 4: 1/17')
    expect(quality_eps2(qcs, (0, 1, 3), qparams()) == 0, 'the quality oracle: box5 0 1 3 is not FC')

    def qverdict(checker, qp, grasps, change=None, status=None, out=None):
        r = Round(checker=checker, arity=3, complete=False, base='box5.txt', contacts_name='set.txt', contacts=qcanon,
                  proof=certify_quality(tools, qcanon, qp, grasps), grasps=None, flags=[], qp=dict(qp), qp0=dict(qp))
        if change:
            change(r)
            r.kinds = ['crafted']
        paths = camp.write(r, camp.round_dir)
        if status is None:
            status, out, _ = lie(r, paths)
        return judge(r, status, out, b'', paths)

    def qset(**kw):
        def f(r):
            r.qp.update(kw)
        return f

    def qmove(r):
        moved = [list(c) for c in qcs]
        moved[0][0] += 1
        r.contacts = canonical_text(moved).encode()

    camp = Campaign(tools, judge, random.Random(1), work, [('box5.txt', box5, 5)], quiet=True)
    for checker in QFORMS:
        for metric, e in (('L1', Fraction(1, 14)), ('Linf', Fraction(4, 21))):
            for rel in ('=', '>=', '<='):
                got = qverdict(checker, qparams(metric, (rel, e)), [(0, 1, 2)])
                expect(got[0] == 'accepted-true', 'an honest quality claim (%s, %s %s) is true: %s' % (checker, metric, rel, got))
        for what, qp, grasps, change in [
                ('eps^2 >= 1/14 (1 + 2^-60)', qparams(claim=('>=', Fraction(1, 14) * (1 + tiny))), [(0, 1, 2)], None),
                ('eps^2 <= 1/14 (1 - 2^-60)', qparams(claim=('<=', Fraction(1, 14) * (1 - tiny))), [(0, 1, 2)], None),
                ('eps^2 = 1/14 for 0 3 4 too', qparams(), [(0, 1, 2), (0, 3, 4)], None),
                ('Linf on the command line', qparams(), [(0, 1, 2)], qset(metric='Linf')),
                ('another center', qparams(), [(0, 1, 2)], qset(center=(Fraction(1), Fraction(0)))),
                ('another torque scale', qparams(), [(0, 1, 2)], qset(scale=('scale', Fraction(2)))),
                ('unit edges (irrational)', qparams(), [(0, 1, 2)], qset(normalise='edge')),
                ('a contact moved', qparams(), [(0, 1, 2)], qmove)]:
            got = qverdict(checker, qp, grasps, change)
            expect(got[0] == 'accepted-false', 'a false quality claim (%s, %s) is flagged: %s' % (what, checker, got))
        got = qverdict(checker, qparams(), [(0, 1, 2)], status=0,
                       out=b'certificates 1 hold 1 fail 0\nabout Linf eps^2 = 1/14 (center (0, 0), torque scale 1, '
                           b'normalise none) of triples of 5 contacts, sha256 ' + b'ab' * 32 + b'\n')
        expect(got[0] == 'accepted-false', 'a wrong quality about line is flagged: %s' % (got,))
    # A short campaign through the liar: false acceptances found, kept, and the status is 1.
    out_dir = os.path.join(work, 'liar-campaign')
    shutil.rmtree(out_dir, ignore_errors=True)
    os.makedirs(out_dir)
    camp = Campaign(tools, judge, random.Random(7), out_dir, pool, checker=lie, quiet=True)
    for _ in range(80):
        camp.one_round()
    kept = [d for d in os.listdir(out_dir) if d.startswith('finding-')]
    expect(camp.findings >= 10 and len(kept) == camp.findings,
           'the lying checker: %d findings, %d kept' % (camp.findings, len(kept)))
    expect(all(os.path.exists(os.path.join(out_dir, d, 'command')) for d in kept), 'every finding has its command')
    ctl = camp.counts.get('(control: no tampering)', {})
    expect(not ctl.get('accepted-false'), 'the lying checker: controls are true claims')
    if not quiet or failures:
        print('mutate_proofs: self-test: %s (the lying checker: %d findings in 80 rounds)' % (
            'FAILED: ' + '; '.join(failures) if failures else 'the judge flags every false acceptance shown',
            camp.findings), file=sys.stderr)
    return 1 if failures else 0


# ---------------------------------------------------------------------------------------------

def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--seconds', type=float, default=60, help='campaign length (default 60)')
    ap.add_argument('--seed', type=int, default=1, help='campaign seed (default 1): round i is the same')
    ap.add_argument('--bin-dir', default=os.path.join(SOURCE_DIR, 'build'),
                    help='the directory of exactgrasp and exactgrasp-check (default build/)')
    ap.add_argument('--out', default='mutate-proofs-out', help='findings and work files (default ./mutate-proofs-out)')
    ap.add_argument('--max-findings', type=int, default=50, help='stop after this many findings (default 50)')
    ap.add_argument('--quiet', action='store_true')
    ap.add_argument('--self-test', action='store_true', help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if not 0 < args.seconds <= 1e7:
        ap.error('--seconds must be in (0, 1e7]')
    out_dir = os.path.abspath(args.out)
    for d in os.listdir(out_dir) if os.path.isdir(out_dir) else []:
        if d.startswith('finding-') or d == 'work':
            shutil.rmtree(os.path.join(out_dir, d))
    work = os.path.join(out_dir, 'work')
    os.makedirs(work, exist_ok=True)
    tools = Tools(os.path.abspath(args.bin_dir), work)
    pool = build_pool(tools, args.seed, args.quiet)
    if self_test(tools, pool, args.quiet or not args.self_test) != 0:
        return 1
    if args.self_test:
        return 0
    start = time.monotonic()
    camp = Campaign(tools, Judge(tools), random.Random(args.seed), out_dir, pool, quiet=args.quiet)
    deadline, shown = start + args.seconds, start
    while time.monotonic() < deadline and camp.findings < args.max_findings:
        camp.one_round()
        if not args.quiet and time.monotonic() - shown > 60:
            shown = time.monotonic()
            print('mutate_proofs: %d rounds, %d findings, %.0f s left' % (camp.rounds, camp.findings,
                                                                          deadline - shown), file=sys.stderr)
    text = camp.summary(time.monotonic() - start, args.seed)
    print(text)
    with open(os.path.join(out_dir, 'summary.txt'), 'w') as f:
        f.write(text + '\n')
    return 1 if camp.findings else 2 if camp.harness_errors else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
