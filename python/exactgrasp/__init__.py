"""exactgrasp: exact enumeration and verification of planar force-closure grasps.

Every decision is exact (rationals, filtered signs with an exact fallback); see docs/python.md.

Numbers: ints, ``fractions.Fraction``, ``decimal.Decimal`` and strings of the file grammar
("0.1" is 1/10, "7/3", "1.5e-3") are exact. A float (Python or numpy) is taken at its exact
binary value: ``0.1`` is 3602879701896397/36028797018963968, not 1/10 — pass ``"0.1"`` (or
``Fraction(1, 10)``) when the decimal is meant.

Bad input raises ``InputError`` (a ``ValueError``) with the message the command line prints.
"""
import builtins as _builtins
import itertools as _itertools
import json as _json
import math as _math
import numbers as _numbers
import os as _os
from decimal import Decimal as _Decimal
from fractions import Fraction

import numpy as _np

from . import _core
from ._core import Certificate, Contacts, Difference, Generated, InputError, SpatialContacts, VerifyReport, families

__version__ = _core.__version__
__all__ = [
    "Certificate", "CheckReport", "Contacts", "Difference", "Fraction", "Generated", "InputError", "Margin",
    "SpatialContacts", "VerifyReport", "certify", "certify_quality", "check", "check_quality", "QualityCheckReport",
    "contacts", "enumerate", "families", "fc_grasps", "fc_pairs",
    "fc_triples",
    "generate", "is_force_closure", "margin", "parse", "quality", "Quality", "read", "verify",
]


# The readers' limit on one number's text (exact/reader.hpp kMaxNumberLength) and the bits beyond
# which an integer certainly has more digits than that (2^b > 10^100000 for b > 332192.81).
_MAX_NUMBER_LENGTH = 100000
_MAX_BITS = 332193


def _int_text(i, where):
    """An integer's decimal digits, whatever its size up to the readers' limit: str() is refused
    beyond int_max_str_digits (4300 by default), a Decimal's str() is not."""
    i = int(i)
    if i.bit_length() > _MAX_BITS:
        raise InputError(f"<python>: {where}: expected a number: integer, decimal or fraction n/d, got an "
                         f"integer of more than {_MAX_NUMBER_LENGTH} digits (the limit is {_MAX_NUMBER_LENGTH} characters)")
    return str(i) if i.bit_length() <= 2000 else str(_Decimal(i))  # 2000 bits: < 640 digits, the least limit


def _text(v, where):
    """One number as exact text of the file grammar (read, with its limits, by the C++ reader)."""
    if isinstance(v, str):
        return v
    if isinstance(v, (bool, _np.bool_)):
        raise TypeError(f"{where}: a bool is not a number")
    if isinstance(v, _numbers.Integral):
        return _int_text(v, where)
    if isinstance(v, _Decimal):
        if not v.is_finite():
            raise InputError(f"<python>: {where}: {v} is not a finite number")
        # Its digits and exponent (no power of ten is computed here): the reader refuses an
        # exponent beyond +-100000 or a text of more than 100000 characters, as in a file.
        sign, digits, exponent = v.as_tuple()
        text = "".join(map(str, digits))
        if exponent < 0 and -exponent <= len(text):  # 1.5, not 15e-1: a point costs one character
            text = f"{text[:exponent]}.{text[exponent:]}"
        elif exponent != 0:
            text = f"{text}e{exponent}"
        return ("-" if sign else "") + text
    if isinstance(v, (float, _np.floating)):
        if not _math.isfinite(float(v)):
            raise InputError(f"<python>: {where}: {v} is not a finite number")
        f = Fraction(float(v))  # the exact binary value
        return f"{f.numerator}/{f.denominator}"
    if isinstance(v, _numbers.Rational):  # Fraction among them
        return f"{_int_text(v.numerator, where)}/{_int_text(v.denominator, where)}"
    raise TypeError(f"{where}: {type(v).__name__} is not a number (use int, Fraction, str or float)")


def _rows(name, a, n, width):
    """A (n, width...) input as Python lists (object arrays and lists kept exact)."""
    if isinstance(a, _np.ndarray):
        arr = a
    else:
        arr = _np.array(a, dtype=object)
    if arr.ndim == 1 and width == () and arr.shape[0] == n:
        return [[x] for x in arr.tolist()]
    if tuple(arr.shape[1:]) != width or (n is not None and arr.shape[0] != n):
        want = ", ".join(["n"] + [str(w) for w in width])
        raise InputError(f"<python>: {name}: expected an array of shape ({want}), got shape {tuple(arr.shape)}")
    return [_np.asarray(r, dtype=object).reshape(-1).tolist() for r in arr]


# The field names of the C++ side's messages (module.cpp contacts_from_text).
_NORMAL_FIELDS = ("p[0]", "p[1]", "n[0]", "n[1]", "mu")
_EDGE_FIELDS = ("p[0]", "p[1]", "edges[0][0]", "edges[0][1]", "edges[1][0]", "edges[1][1]")


def contacts(positions, normals=None, mu=None, *, edges=None, gamma=None, edges_count=None, ids=None,
             source="<python>"):
    """A contact set from arrays: positions (n, 2) with normals (n, 2) and mu (n,) (or one mu for
    all), or positions with explicit cone edges (n, 2, 2) ([c][0] left, [c][1] right).

    Spatial (docs/spatial.md): positions (n, 3) with normals (n, 3) and mu (the rational pyramid of
    `edges_count` edges, default 4), or explicit edges (n, m, 3) (a list of per-contact lists of
    3-vectors may have different m; normals optional then); gamma (n,) or one value: soft fingers.
    Returns a SpatialContacts.

    Exact input: ints, Fractions, strings ("0.1" is 1/10); floats at their exact binary value.
    """
    if _np.ndim(positions) == 2 and _np.shape(positions)[1] == 3:
        return _spatial_contacts(positions, normals, mu, edges, gamma, edges_count, ids, source)
    if gamma is not None or edges_count is not None:
        raise InputError("<python>: gamma and edges_count are for spatial contacts (positions (n, 3))")
    pos = _rows("positions", positions, None, (2,))
    n = len(pos)
    rows = []
    if edges is not None:
        if normals is not None or mu is not None:
            raise InputError("<python>: give normals and mu, or edges, not both")
        e = _rows("edges", edges, n, (2, 2))
        for c in range(n):
            rows.append([_text(v, f"contacts[{c}].{f}") for v, f in zip(pos[c] + e[c], _EDGE_FIELDS)])
    else:
        if normals is None or mu is None:
            raise InputError("<python>: contacts need normals and mu (or edges)")
        nn = _rows("normals", normals, n, (2,))
        if _np.ndim(mu) == 0:
            mus = [[mu]] * n
        else:
            mus = _rows("mu", mu, n, ())
        for c in range(n):
            rows.append([_text(v, f"contacts[{c}].{f}") for v, f in zip(pos[c] + nn[c] + mus[c], _NORMAL_FIELDS)])
    id_list = [] if ids is None else [str(i) for i in ids]
    if ids is not None and len(id_list) != n:
        raise InputError(f"<python>: ids: one id per contact: {n} contacts, {len(id_list)} ids")
    return _core._contacts_from_text(rows, id_list, source)  # repeated ids: the reader's error


def _spatial_contacts(positions, normals, mu, edges, gamma, edges_count, ids, source):
    """A SpatialContacts from arrays, through the spatial JSON reader (its checks and messages)."""
    pos = _rows("positions", positions, None, (3,))
    n = len(pos)

    def per_contact(name, v):
        if v is None:
            return [None] * n
        if _np.ndim(v) == 0:
            return [v] * n
        return [r[0] for r in _rows(name, v, n, ())]

    def vec(v, where):
        return [_text(x, f"{where}[{k}]") for k, x in _builtins.enumerate(v)]

    if edges is None and (normals is None or mu is None):
        raise InputError("<python>: spatial contacts need normals and mu (or edges)")
    if edges is not None and mu is not None:
        raise InputError("<python>: give normals and mu, or edges, not both")
    if normals is not None and _np.ndim(normals) == 2 and _np.shape(normals)[1] != 3:
        raise InputError(f"<python>: normals: expected an array of shape (n, 3) (positions of shape {_np.shape(positions)}: "
                         f"spatial contacts), got shape {_np.shape(normals)}; planar contacts have positions and normals "
                         "of shape (n, 2)")
    nn = _rows("normals", normals, n, (3,)) if normals is not None else [None] * n
    mus, gammas = per_contact("mu", mu), per_contact("gamma", gamma)
    if edges is not None and len(edges) != n:
        raise InputError(f"<python>: edges: one list of edges per contact: {n} contacts, {len(edges)} lists")
    id_list = None if ids is None else [str(i) for i in ids]
    if id_list is not None and len(id_list) != n:
        raise InputError(f"<python>: ids: one id per contact: {n} contacts, {len(id_list)} ids")
    out = []
    for c in range(n):
        d = {"p": vec(pos[c], f"contacts[{c}].p")}
        if nn[c] is not None:
            d["n"] = vec(nn[c], f"contacts[{c}].n")
        if edges is not None:
            d["edges"] = [vec(_np.asarray(e, dtype=object).reshape(-1).tolist(), f"contacts[{c}].edges[{j}]")
                          for j, e in _builtins.enumerate(edges[c])]
        else:
            d["mu"] = _text(mus[c], f"contacts[{c}].mu")
        if gammas[c] is not None:
            d["gamma"] = _text(gammas[c], f"contacts[{c}].gamma")
        if id_list is not None:
            d["id"] = id_list[c]
        out.append(d)
    count = 4 if edges_count is None else edges_count
    if isinstance(count, bool) or not isinstance(count, _numbers.Integral):
        raise TypeError(f"edges_count must be an int, got {type(count).__name__}")
    return _core._spatial_parse(_json.dumps({"contacts": out}), source + ".json", int(count))


def fc_grasps(contacts, fingers, *, threads=1):
    """Every FC grasp of `fingers` contacts (2 to 8) of a spatial set, lexicographic, as a
    (K, fingers) int32 array (docs/spatial.md: exact, the filtered test in R^6)."""
    c = _as_contacts(contacts)
    if not isinstance(c, SpatialContacts):
        raise TypeError("fc_grasps takes spatial contacts (positions (n, 3)); planar sets: fc_triples, fc_pairs")
    if isinstance(fingers, bool) or not isinstance(fingers, _numbers.Integral):
        raise TypeError(f"fingers must be an int, got {type(fingers).__name__}")
    return _core._spatial_fc(c, int(fingers), _threads(threads))


def read(path, *, as_double=False):
    """Any contact file the command line reads (.json, or plain text); the same errors. A spatial
    file (docs/formats.md "Spatial contacts and grasps") gives a SpatialContacts."""
    p = _os.fspath(path)
    if _core._spatial_dimension(p) == 3:
        return _core._spatial_read(p, as_double)
    return _core._read(p, as_double)


def parse(text, name="<text>"):
    """A contact set from text in memory; `name` picks the format (ending in .json: JSON)."""
    return _core._parse(text, name)


def _as_contacts(c):
    if isinstance(c, (Contacts, SpatialContacts)):
        return c
    if isinstance(c, Generated):
        return c.contacts
    if isinstance(c, (str, _os.PathLike)):
        return read(c)
    raise TypeError("expected exactgrasp.Contacts or SpatialContacts (from contacts(), read() or generate()) or a path")


def _tol(tolerance):
    """None (the engine's default) or the tolerance as exact text, which the C++ side reads as
    `enumerate --tolerance T` does: a number >= 0 (nan, inf and negatives are errors)."""
    return None if tolerance is None else _text(tolerance, "tolerance")


def _threads(threads):
    if isinstance(threads, bool) or not isinstance(threads, _numbers.Integral):
        raise TypeError(f"threads must be an int, got {type(threads).__name__}")
    if not 1 <= threads <= 1024:  # as `enumerate --threads`
        raise InputError(f"<python>: threads: expected an integer from 1 to 1024, got {threads}")
    return int(threads)


def _shard(shard):
    """`shard` as (k, N) ints with 0 <= k < N <= 2^20 (`enumerate --shard k/N`), or None."""
    if shard is None:
        return None
    if isinstance(shard, (str, bytes)) or not hasattr(shard, "__len__") or len(shard) != 2:
        raise TypeError(f"shard must be a pair (k, N), got {shard!r}")
    k, n = shard
    for name, x in (("k", k), ("N", n)):
        if isinstance(x, bool) or not isinstance(x, _numbers.Integral):
            raise TypeError(f"shard: {name} must be an int, got {type(x).__name__} {x!r}")
    if not (1 <= n <= 1 << 20 and 0 <= k < n):
        raise InputError(f"<python>: shard: expected (k, N) with 0 <= k < N <= 2^20, got ({k}, {n})")
    return (int(k), int(n))


def enumerate(contacts, engine="fast", *, pairs=False, tolerance=None, threads=1, shard=None):
    """FC triples (or pairs) as a (K, 3) (or (K, 2)) int32 array, lexicographic, from an engine:
    "exact", "brute", "fast" (doubles with a tolerance: NOT exact; docs/fast.md), "double-brute".
    `threads`: the exact and fast engines' triples on that many threads, through the command
    line's driver (`enumerate --threads`); the same array whatever the number.
    `shard=(k, N)`: only the grasps whose smallest index is in shard k of N (`enumerate --shard
    k/N`'s cut): the N shards' arrays, concatenated in order, are the whole array."""
    c = _as_contacts(contacts)
    if isinstance(c, SpatialContacts):  # the filtered exact test in R^6 (docs/spatial.md)
        if engine not in ("exact", "brute", "fast") or tolerance is not None or shard is not None:
            raise InputError("<python>: spatial contacts: only the exact test (no engine choice, tolerance or shard)")
        return _core._spatial_fc(c, 2 if pairs else 3, _threads(threads))
    if pairs:
        return _core._fc_pairs(c, engine, _tol(tolerance), _shard(shard))
    return _core._fc_triples(c, engine, _tol(tolerance), _threads(threads), _shard(shard))


def fc_triples(contacts, engine="exact", *, tolerance=None, threads=1, shard=None, callback=None, min_quality=None,
               top=None, quality="L1", center=(0, 0), torque_scale=1, torque_scaling=None, normalise="normal"):
    """Every FC triple i < j < k once, lexicographic, as a (K, 3) int32 numpy array (the GIL is
    released while the engine runs; `threads` and `shard` as for enumerate). With `callback`,
    callback(i, j, k) is called per triple. With `min_quality` Q and/or `top` K (enumerate
    --min-quality / --top): only the triples with exact eps >= Q (docs/quality.md: `quality` is
    the metric, the other parameters as for quality()), and the K of largest eps, best first, ties
    in lexicographic order (within the shard, with `shard`)."""
    a = enumerate(contacts, engine, tolerance=tolerance, threads=threads, shard=shard)
    if (min_quality is not None or top is not None) and isinstance(_as_contacts(contacts), SpatialContacts):
        raise InputError("<python>: quality is planar only (spatial contacts: no min_quality or top)")
    if min_quality is not None or top is not None:
        if top is not None and (isinstance(top, bool) or not isinstance(top, _numbers.Integral) or top <= 0):
            raise ValueError(f"top must be a positive integer, got {top!r}")
        if torque_scaling is not None:
            if torque_scale != 1:
                raise ValueError("give torque_scale (divides) or torque_scaling (multiplies), not both")
            torque_scale = 1 / Fraction(_rational_text(torque_scaling, "torque_scaling"))
        ts = "max-radius" if torque_scale == "max-radius" else _rational_text(torque_scale, "torque_scale")
        mq = "" if min_quality is None else _rational_text(min_quality, "min_quality")
        if min_quality is not None and Fraction(mq) < 0:
            raise ValueError("min_quality must be >= 0")
        cx, cy = center
        kept = _core._rank_by_quality(_as_contacts(contacts), a.tolist(), quality, _rational_text(cx, "center[0]"),
                                      _rational_text(cy, "center[1]"), ts, normalise, mq, int(top or 0))
        a = a[_np.asarray(kept, dtype=_np.int64)] if kept else a[:0]
    if callback is None:
        return a
    for i, j, k in a.tolist():
        callback(i, j, k)
    return None


def fc_pairs(contacts, engine="exact", *, tolerance=None, shard=None, callback=None):
    """Every FC pair j < k, lexicographic, as a (K, 2) int32 array (or to callback(j, k));
    `shard=(k, N)`: the pairs whose first index is in shard k (as enumerate)."""
    a = enumerate(contacts, engine, pairs=True, tolerance=tolerance, shard=shard)
    if callback is None:
        return a
    for j, k in a.tolist():
        callback(j, k)
    return None


def _grasp(g, name="grasp"):
    """A grasp's contact indices as Python ints. Only integers (int, numpy integer) are indices: a
    float (even 1.0), a bool or anything else is a TypeError naming `name` and the index."""
    items = _np.asarray(g, dtype=object).reshape(-1).tolist()
    for k, x in _builtins.enumerate(items):
        if isinstance(x, (bool, _np.bool_)) or not isinstance(x, _numbers.Integral):
            raise TypeError(f"{name}: index {k + 1}: a contact index is an integer, got {type(x).__name__} {x!r}")
    return [int(x) for x in items]


def is_force_closure(contacts, grasp):
    """Whether the contacts `grasp` (any number of indices) together are force closure. Exact."""
    c = _as_contacts(contacts)
    if isinstance(c, SpatialContacts):
        return _core._spatial_is_fc(c, _grasp(grasp))
    return _core._is_force_closure(c, _grasp(grasp))


class Margin:
    """The signed margin of a grasp: `exact` (a Fraction; > 0 iff FC, 0 exactly on the boundary),
    `value` (its nearest float, for people), `direction` (a wrench direction attaining it)."""

    __slots__ = ("exact", "value", "direction")

    def __init__(self, exact, direction):
        self.exact = exact
        self.value = float(exact)
        self.direction = direction

    def __float__(self):
        return self.value

    def __repr__(self):
        return f"Margin({self.exact} ≈ {self.value:.6g})"


def margin(contacts, grasp):
    """The exact signed margin of a grasp (verify's margin): Margin(exact, value, direction)."""
    exact, direction = _core._margin(_as_contacts(contacts), _grasp(grasp))
    return Margin(exact, direction)


class Quality:
    """The Ferrari–Canny epsilon of a grasp (docs/quality.md): `exact` is eps as a Fraction when it
    is rational, else the certified interval (lower, upper) of Fractions, width 10^-digits; `eps2`
    the exact eps² (a Fraction, None when the wrenches need square roots); `value` a float for
    people; `fc` (eps > 0 iff force closure); `facet` the closest facet's three points."""

    __slots__ = ("exact", "eps2", "lower", "upper", "value", "fc", "facet")

    def __init__(self, fc, rational, eps2, eps, lower, upper, facet):
        self.fc = fc
        self.eps2 = eps2
        self.lower = lower
        self.upper = upper
        self.exact = eps if eps is not None else (lower, upper)
        self.value = float(eps) if eps is not None else float((lower + upper) / 2)
        self.facet = tuple(facet)

    def __float__(self):
        return self.value

    def __repr__(self):
        if isinstance(self.exact, Fraction):
            return f"Quality({self.exact} ≈ {self.value:.6g})"
        return f"Quality([{self.lower}, {self.upper}] ≈ {self.value:.6g})"


def _rational_text(x, name):
    """An exact rational's text for the core: int, Fraction, float (its exact binary value),
    Decimal or a string in the number syntax."""
    if isinstance(x, str):
        return x
    if isinstance(x, (bool, _np.bool_)):
        raise TypeError(f"{name}: a number, got {x!r}")
    try:
        return str(Fraction(x))
    except (TypeError, ValueError) as e:
        raise TypeError(f"{name}: a number, got {x!r}") from e


def quality(contacts, grasp, metric="L1", *, center=(0, 0), torque_scale=1, torque_scaling=None,
            normalise="normal", digits=20):
    """The exact Ferrari–Canny epsilon of a grasp (docs/quality.md): metric "L1" or "Linf"; the
    torque is taken about `center` and divided by `torque_scale` (GraspIt!: the object's max radius,
    or "max-radius") or multiplied by `torque_scaling` (Dex-Net); forces normalised to a unit
    normal component ("normal"), unit length ("edge") or as given ("none"). Returns a Quality."""
    ts = _quality_scale(torque_scale, torque_scaling)
    cx, cy = center
    r = _core._quality(_as_contacts(contacts), _grasp(grasp), metric, _rational_text(cx, "center[0]"),
                       _rational_text(cy, "center[1]"), ts, normalise, int(digits))
    return Quality(*r)


def _quality_scale(torque_scale, torque_scaling):
    """The torque scale's text for the core (torque_scaling S is 1/S)."""
    if torque_scaling is not None:
        if torque_scale != 1:
            raise ValueError("give torque_scale (divides) or torque_scaling (multiplies), not both")
        s = Fraction(_rational_text(torque_scaling, "torque_scaling"))
        if s <= 0:
            raise ValueError("torque_scaling must be > 0")
        torque_scale = 1 / s
    return "max-radius" if torque_scale == "max-radius" else _rational_text(torque_scale, "torque_scale")


def certify_quality(contacts, grasps=None, metric="L1", *, center=(0, 0), torque_scale=1, torque_scaling=None,
                    normalise="normal", pairs=False):
    """Quality certificates (docs/quality.md "Certificates") for the grasps (every triple, or pair
    with pairs=True, when None) as the text `exactgrasp certify --quality` writes: a header and one
    line per grasp proving its eps² exactly. Rational wrenches only: an InputError names the contact
    whose normalised wrenches need an irrational square root."""
    c = _as_contacts(contacts)
    arity = 2 if pairs else 3
    if grasps is None:
        grasps = list(_itertools.combinations(range(len(c)), arity))
    rows = [_grasp(g, f"grasps[{r}]") for r, g in _builtins.enumerate(_np.asarray(grasps, dtype=object).reshape(-1, arity))]
    cx, cy = center
    return _core._certify_quality(c, rows, metric, _rational_text(cx, "center[0]"), _rational_text(cy, "center[1]"),
                                  _quality_scale(torque_scale, torque_scaling), normalise, arity)


class QualityCheckReport:
    """The verdict on quality certificates (as `exactgrasp check --quality`): `total`, `held`,
    `failures` [(line, why)] (the first 100; `failed` counts all), `refused` (the header is for other
    parameters than the ones given: nothing checked), `about` (the claim: metric, relation, value,
    parameters, arity, n and the contact set's SHA-256) and `ok` (no refusal, at least one line,
    none fails)."""

    def __init__(self, refused, header, expected_header, total, failed, failures, about):
        self.refused, self.header, self.expected_header = refused, header, expected_header
        self.total, self.failed, self.failures, self.about = total, failed, list(failures), about
        self.held = total - failed

    @property
    def ok(self):
        return not self.refused and self.total > 0 and self.failed == 0

    def __bool__(self):
        return self.ok

    def __repr__(self):
        if self.refused:
            return f"<exactgrasp.QualityCheckReport refused: for '{self.header}', not '{self.expected_header}'>"
        return f"<exactgrasp.QualityCheckReport certificates {self.total} hold {self.held} fail {self.failed}>"


def check_quality(contacts, certificates, metric="L1", *, center=(0, 0), torque_scale=1, torque_scaling=None,
                  normalise="normal", pairs=False, claim_eps2=None, at_least_eps2=None, at_most_eps2=None):
    """Check quality certificates (a text starting with "q ", or a file's path) with the checker's
    core, as `exactgrasp check --quality`: the points from `contacts` and the parameters given
    here, never from the certificates, and the claim yours: exactly one of claim_eps2 (eps² = Q),
    at_least_eps2 (>=) and at_most_eps2 (<=). Returns a QualityCheckReport."""
    claims = [(k, v) for k, v in (("claim_eps2", claim_eps2), ("at_least_eps2", at_least_eps2),
                                  ("at_most_eps2", at_most_eps2)) if v is not None]
    if len(claims) != 1:
        raise ValueError("give exactly one of claim_eps2, at_least_eps2 and at_most_eps2")
    c = _as_contacts(contacts)
    if isinstance(certificates, str) and certificates.startswith("q "):
        text, path = certificates, "<python>"
    else:
        path = _os.fspath(certificates)
        text = _core._read_file(path).decode("utf-8", errors="surrogateescape")
    cx, cy = center
    r = _core._check_quality(c, text, path, 2 if pairs else 3, metric, _rational_text(cx, "center[0]"),
                             _rational_text(cy, "center[1]"), _quality_scale(torque_scale, torque_scaling), normalise,
                             claims[0][0], _rational_text(claims[0][1], claims[0][0]))
    return QualityCheckReport(*r)


def certify(contacts, grasps=None, *, pairs=False):
    """A Certificate (proof of FC or not FC) for one grasp, or a list of them for a list of grasps;
    without grasps, for every triple (or pair): what `exactgrasp certify` writes."""
    c = _as_contacts(contacts)
    if grasps is None:
        n = len(c)
        if pairs:
            grasps = [(i, j) for i in range(n) for j in range(i + 1, n)]
        else:
            grasps = [(i, j, k) for i in range(n) for j in range(i + 1, n) for k in range(j + 1, n)]
        return [_core._certificate(c, list(g)) for g in grasps]
    arr = _np.asarray(grasps, dtype=object)
    if arr.ndim == 1:
        return _core._certificate(c, _grasp(arr))
    return [_core._certificate(c, _grasp(g, f"grasps[{r}]")) for r, g in _builtins.enumerate(arr)]


class CheckReport:
    """The checker's verdict on certificates: `total`, `held`, `failures` [(grasp, why)], `ok`
    (as `exactgrasp check`'s exit status 0: at least one certificate and none fails — no
    certificates prove nothing), `message` ("no certificates: nothing is proved" then, else None)."""

    def __init__(self, total, failures):
        self.total = total
        self.failures = failures
        self.held = total - len(failures)

    @property
    def ok(self):
        return self.total > 0 and not self.failures

    @property
    def message(self):
        return "no certificates: nothing is proved" if self.total == 0 else None

    def __bool__(self):
        return self.ok

    def __repr__(self):
        text = f"<exactgrasp.CheckReport certificates {self.total} hold {self.held} fail {len(self.failures)}"
        return text + (f": {self.message}>" if self.message else ">")


def check(contacts, certificates, *, pairs=None):
    """Re-check certificates with the standalone checker's core (as `exactgrasp check`): one
    Certificate, a list of them, or the path of a JSON-lines file. Returns a CheckReport.

    What is claimed is yours, as on the command line: a file is checked as proving triples
    (`pairs=True`: pairs), and so is a list with `pairs=False`/`True`; a grasp of another size is
    an InputError naming it (the CLI's exit 2). With `pairs=None` (the default for Certificate
    objects) each certificate is checked for the grasp it names."""
    c = _as_contacts(contacts)
    where = "<python>"
    if isinstance(certificates, (str, _os.PathLike)):
        path = _os.fspath(certificates)
        text = _core._read_file(path).decode("utf-8", errors="surrogateescape")
        certs = _core._read_certificates(text, path, c)
        where = path
        if pairs is None:
            pairs = False
    elif isinstance(certificates, Certificate):
        certs = [certificates]
    else:
        certs = list(certificates)
    arity = 0 if pairs is None else (2 if pairs else 3)
    for cert in certs:
        if arity and not cert.cover and len(cert.grasp) != arity:
            raise InputError(f"{where}: grasp {' '.join(map(str, cert.grasp))}: a grasp of {len(cert.grasp)} "
                             f"contact(s); expected {arity} ("
                             + ("pairs=True" if arity == 2 else "triples, the default; pairs=True for pairs") + ")")
    failures = []
    for cert in certs:
        why = _core._check(c, cert, arity)
        if why:
            failures.append((cert.grasp, why))
    return CheckReport(len(certs), failures)


def verify(contacts, grasps, *, pairs=False, tolerate_margin=None, tolerate_zero=False, subset=False,
           margins=False, one_based=False, header=False, columns=None, ids=False, max_explained=1000):
    """Another tool's grasp list against the exact truth, as `exactgrasp verify` (the same C++
    code): a VerifyReport with the counts (missing, extra, agree, tolerated_missing,
    tolerated_extra, unlisted, reported, duplicates), `ok`, `summary` (by reason), and
    `differences`, each with the reason (key, reason, details), the exact margin and a certificate.

    `grasps`: a (K, 3) (or (K, 2) with pairs=True) array or list of index lists in any order, or
    the path of a grasp-list file (`header`, `columns` ("2,3,4" or "i,j,k") and `ids` read the
    CSV variants, as the command line's options of those names).

    The planner options (docs/planners.md), with the command line's meaning:
      tolerate_margin=EPS  a difference whose exact margin m has 0 < |m| <= EPS is tolerated
                           (counted in tolerated_missing/extra, not in missing/extra). EPS is exact,
                           on the normalised-margin scale: a str ("1e-9" is 1/10^9), Fraction or
                           int; a float is its exact binary value (1e-9 is not 1/10^9).
      tolerate_zero=True   also tolerate margin exactly 0 (grasps on the FC boundary).
      subset=True          soundness only (top-k lists): FC grasps not listed are `unlisted`.
      margins=True         `margins`: (grasp, line, exact margin) per listed grasp in list order;
                           `ranked`: whether the list is ranked best first; `ranking`: in words.
      one_based=True       indices count from 1, in `grasps` and in the report (certificates
                           stay 0-based: the proof format).
    """
    c = _as_contacts(contacts)
    arity = 2 if pairs else 3
    band = None if tolerate_margin is None else _text(tolerate_margin, "tolerate_margin")
    cols = "" if columns is None else (columns if isinstance(columns, str) else ",".join(str(x) for x in columns))
    flags = (int(max_explained), band, bool(tolerate_zero), bool(subset), bool(margins), bool(one_based),
             bool(header), cols, bool(ids))
    if isinstance(grasps, (str, _os.PathLike)):
        return _core._verify(c, None, _os.fspath(grasps), arity, *flags)
    if header or columns is not None or ids:
        raise InputError("<python>: header, columns and ids describe a grasp-list file, not an array")
    arr = _np.asarray(grasps)
    if arr.size == 0:  # [] is a float array to numpy: an empty list of grasps
        arr = _np.zeros((0, arity), _np.int64)
    if arr.dtype.kind not in "iu":
        if arr.dtype.kind == "O" and all(isinstance(x, _numbers.Integral) for x in arr.reshape(-1).tolist()):
            arr = arr.astype(_np.int64)
        else:
            raise InputError(f"<reported>: grasp indices must be integers, got dtype {arr.dtype}")
    return _core._verify(c, arr, "", arity, *flags)


def generate(family, seed, *, min_n=3, max_n=8):
    """One deterministic case of a fuzz family (families() lists them): a Generated with
    .contacts, .family, .roles. The same (family, seed, min_n, max_n) give the same set."""
    return _core._generate(str(family), int(seed), int(min_n), int(max_n))
