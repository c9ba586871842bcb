#!/usr/bin/env python3
"""What every adapter of contrib/peers needs: the contact set of one suite case in the form the
outside tools take (a position, an inward unit normal and a friction coefficient per contact), and
their functions loaded from the user's own checkout.

    peer_input.py CONTACTS.txt              # one line per contact: "x y nx ny mu" in %.17g
    peer_input.py --same-mu CONTACTS.txt    # exit 0 if every contact has the same mu (exact), else 1

CONTACTS.txt is the plain text `suite run` writes for {contacts.txt} (docs/formats.md:
"x y lx ly rx ry" per line, numbers as integers, decimals or fractions). The numbers are read as
exact fractions; the normal n = l/|l| + r/|r| (normalised) and mu = tan(half the cone angle) are
computed to 80 digits and rounded once to doubles, and a normal component of 0, mu = 0 and mu = 1
are decided exactly (the conversion adds no error a tool could be blamed for). Whether two contacts have the
same mu is decided exactly (the cosine of the cone angle, squared, with its sign), for the tools
that take one mu for the whole grasp (Dex-Net).

Bad input: a message naming the file, line and field on stderr, exit 2.
"""
import ast
import decimal
import math
import re
import sys
from decimal import Decimal
from fractions import Fraction


# The largest decimal exponent read (10^±300 is what the suite holds; a larger one would make
# Fraction build a huge integer: a hang, not an answer).
MAX_EXPONENT = 10000


class InputError(Exception):
    """Bad input: the message names the file, line and field."""


def read_exact(path):
    """The contacts of a plain-text contact file as exact fractions: [(x, y, lx, ly, rx, ry)]."""
    names = ("x", "y", "lx", "ly", "rx", "ry")
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    out = []
    for number, line in enumerate(lines, 1):
        fields = line.split("#", 1)[0].replace(",", " ").split()
        if not fields:
            continue
        if len(fields) != 6:
            raise InputError(f"{path}:{number}: {len(fields)} fields, expected 6 (x y lx ly rx ry)")
        row = []
        for name, text in zip(names, fields):
            exponent = re.search(r"[eE]([+-]?\d+)$", text)
            if exponent and abs(int(exponent.group(1))) > MAX_EXPONENT:  # Fraction would build 10^e
                raise InputError(f"{path}:{number}: field {name}: exponent out of range (|e| <= {MAX_EXPONENT}): '{text}'")
            try:
                row.append(Fraction(text))
            except (ValueError, ZeroDivisionError):
                raise InputError(f"{path}:{number}: field {name}: not a number: '{text}'")
        if row[2:4] == [0, 0] or row[4:6] == [0, 0]:
            raise InputError(f"{path}:{number}: field {'lx' if row[2:4] == [0, 0] else 'rx'}: a zero edge")
        out.append(tuple(row))
    if not out:
        raise InputError(f"{path}: no contact")
    return out


def cone_key(c):
    """The exact shape of a contact's cone: the sign and the square of the cosine of its angle
    (equal keys: equal mu)."""
    lx, ly, rx, ry = c[2:6]
    d = lx * rx + ly * ry
    return ((d > 0) - (d < 0), d * d / ((lx * lx + ly * ly) * (rx * rx + ry * ry)))


def same_mu(contacts):
    """Whether every contact has the same friction coefficient (decided exactly)."""
    return len({cone_key(c) for c in contacts}) == 1


def to_tool(c):
    """One exact contact as the tools take it: (x, y, nx, ny, mu) as doubles, n the inward unit
    normal (the bisector of the edges) and mu = tan(half the cone angle) = |l x r| / (|l||r| +
    l.r), each computed to 80 digits from the exact edges and rounded once; a normal component
    that is exactly 0 (lx/|l| = -rx/|r|), mu = 0 (l x r = 0) and mu = 1 (l.r = 0) are decided
    exactly first, so that they arrive exact, as a user of the tool would give them."""
    fx, fy, flx, fly, frx, fry = c
    ll, rr = flx * flx + fly * fly, frx * frx + fry * fry
    cross, dot = flx * fry - fly * frx, flx * frx + fly * fry
    zero = [(l > 0) - (l < 0) == -((r > 0) - (r < 0)) and l * l * rr == r * r * ll for l, r in ((flx, frx), (fly, fry))]
    with decimal.localcontext() as ctx:
        ctx.prec = 80
        x, y, lx, ly, rx, ry = (Decimal(v.numerator) / Decimal(v.denominator) for v in c)
        ln, rn = (lx * lx + ly * ly).sqrt(), (rx * rx + ry * ry).sqrt()
        nx, ny = (Decimal(0) if zero[0] else lx / ln + rx / rn), (Decimal(0) if zero[1] else ly / ln + ry / rn)
        norm = (nx * nx + ny * ny).sqrt()
        if zero[0] and zero[1]:
            raise InputError("field lx: a cone of 180 degrees has no friction coefficient")
        mu = Decimal(0) if cross == 0 else Decimal(1) if dot == 0 else abs(lx * ry - ly * rx) / (ln * rn + lx * rx + ly * ry)
        out = (float(x), float(y), float(nx / norm), float(ny / norm), float(mu))
    for name, exact, double in zip(("x", "y"), (fx, fy), out):
        if math.isinf(double) or (double == 0) != (exact == 0):
            raise InputError(f"field {name}: outside the double range the tools take (it rounds to {double!r})")
    return out


def read_tool(path):
    """The contacts of a plain-text contact file as the tools take them: [(x, y, nx, ny, mu)]."""
    out = []
    for number, c in enumerate(read_exact(path), 1):
        try:
            out.append(to_tool(c))
        except InputError as e:
            raise InputError(f"{path}:{number}: {e}")
    return out


def load_functions(path, names, namespace):
    """The top-level functions (or class bodies' static methods, as 'Class.method') `names` of
    the Python file `path` in the user's checkout, compiled into `namespace` without running the
    rest of the file (its imports of packages a planar test does not need, its example code).
    Returns {name: function}."""
    try:
        with open(path, encoding="utf-8") as f:
            tree = ast.parse(f.read(), path)
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror} (is the checkout's path right?)")
    found = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name in names:
            found[node.name] = node
        if isinstance(node, ast.ClassDef):
            for sub in node.body:
                if isinstance(sub, ast.FunctionDef) and f"{node.name}.{sub.name}" in names:
                    sub.decorator_list = []  # @staticmethod: a plain function here
                    found[f"{node.name}.{sub.name}"] = sub
    missing = [n for n in names if n not in found]
    if missing:
        raise InputError(f"{path}: no function {', '.join(missing)} (another commit than the pinned one?)")
    out = {}
    for name, node in found.items():
        module = ast.Module(body=[node], type_ignores=[])
        exec(compile(module, path, "exec"), namespace)
        out[name] = namespace[node.name]
    return out


def main(argv):
    """The command line: the converted contacts, or the exact same-mu test."""
    args = argv[1:]
    check = args[:1] == ["--same-mu"]
    if check:
        args = args[1:]
    if len(args) != 1:
        print("usage: peer_input.py [--same-mu] CONTACTS.txt", file=sys.stderr)
        return 2
    try:
        if check:
            return 0 if same_mu(read_exact(args[0])) else 1
        for c in read_tool(args[0]):
            print(" ".join("%.17g" % v for v in c))
    except InputError as e:
        print(f"peer_input.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
