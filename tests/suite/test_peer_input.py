"""contrib/peers/common (docs/suite.md "Scorecards"): the conversion every adapter feeds its tool,
the loading of a user's functions, the C driver loop and run_driver.sh, without any real tool."""
import os
import shutil
import subprocess
import sys
from fractions import Fraction

import pytest

SOURCE = os.environ.get("EXACTGRASP_SOURCE_DIR",
                        os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
COMMON = os.path.join(SOURCE, "contrib", "peers", "common")
sys.path.insert(0, COMMON)
import peer_input  # noqa: E402


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return str(p)


def test_right_angle_frictionless_and_axis_cones_arrive_exact(tmp_path):
    # mu = 1 (orthogonal edges of unequal length), mu = 0 (equal edges), axis normals: exact doubles.
    path = write(tmp_path, "c.txt", "0 0 1 1 3 -3\n1/3 -2 0 5 0 5\n-1e-300 1e+300 -1 -1 -1 1\n")
    assert peer_input.read_tool(path) == [(0.0, 0.0, 1.0, 0.0, 1.0), (1 / 3, -2.0, 0.0, 1.0, 0.0),
                                          (-1e-300, 1e300, -1.0, 0.0, 1.0)]


def test_mu_is_tan_of_half_the_cone_angle_rounded_once(tmp_path):
    # edges (4, 3) and (4, -3): half angle atan(3/4), mu = 3/4 exactly; (1, 2), (1, -2): mu = tan(atan 2) = 2
    path = write(tmp_path, "c.txt", "0 0 4 3 4 -3\n0 0 1 2 1 -2\n")
    assert [c[4] for c in peer_input.read_tool(path)] == [0.75, 2.0]


def test_same_mu_is_decided_exactly():
    cone = lambda lx, ly, rx, ry: (Fraction(0), Fraction(0), Fraction(lx), Fraction(ly), Fraction(rx), Fraction(ry))
    same = [cone(1, 1, 1, -1), cone(0, 5, 5, 0), cone(-2, 2, -2, -2)]  # three right angles, any size and direction
    assert peer_input.same_mu(same)
    # Just off: an angle 10^-30 wider, and an obtuse cone with the same |cos| (the sign counts).
    assert not peer_input.same_mu(same + [cone(1, 1 + Fraction(1, 10**30), 1, -1)])
    assert not peer_input.same_mu([cone(4, 3, 4, -3), cone(-4, 3, 4, 3)])
    assert peer_input.same_mu([cone(4, 3, 4, -3), cone(8, 6, 8, -6)])


@pytest.mark.parametrize("text,where", [
    ("0 0 1 0 1\n", ":1: 5 fields, expected 6"),
    ("0 0 1 0 1 0\n0 x 1 0 1 0\n", ":2: field y: not a number: 'x'"),
    ("0 0 1 0 1 0\n0 0 0 0 1 0\n", ":2: field lx: a zero edge"),
    ("0 0 1 0 -1 0\n", ":1: field lx: a cone of 180 degrees"),
    ("0 1e999999999 1 0 1 0\n", ":1: field y: exponent out of range"),  # not a hang building 10^e
    ("1e400 0 1 0 1 0\n", ":1: field x: outside the double range the tools take (it rounds to inf)"),
    ("0 0 1 0 1 0\n1e-400 0 1 0 1 0\n", ":2: field x: outside the double range the tools take (it rounds to 0.0)"),
])
def test_bad_input_names_file_line_and_field_exit_2(tmp_path, text, where):
    path = write(tmp_path, "bad.txt", text)
    r = subprocess.run([sys.executable, os.path.join(COMMON, "peer_input.py"), path], capture_output=True, text=True)
    assert r.returncode == 2 and r.stdout == ""
    assert path + where in r.stderr


def test_load_functions_takes_only_the_definitions(tmp_path):
    # The lecture's module-level code (here: an import that fails, an exit) is never run.
    path = write(tmp_path, "lecture.py", "import not_installed_anywhere\ndef f(x):\n    return g(x) + 1\n"
                 "class K:\n    @staticmethod\n    def m(a):\n        return 2 * a\nraise SystemExit(9)\n")
    got = peer_input.load_functions(path, ["f", "K.m"], {"g": lambda x: 10 * x})
    assert got["f"](2) == 21 and got["K.m"](4) == 8
    with pytest.raises(peer_input.InputError, match="lecture.py: no function h"):
        peer_input.load_functions(path, ["f", "h"], {})


@pytest.fixture(scope="module")
def fake_driver(tmp_path_factory):
    """peer_driver.h with a fake tool: FC iff the indices' mu sum to 3 or more; prints to stdout
    itself; aborts on a contact with mu 9 (after what it found before is out)."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if not cc:
        pytest.skip("no C compiler")
    d = tmp_path_factory.mktemp("driver")
    (d / "fake.c").write_text('#include "peer_driver.h"\n'
                              "static int fake(double (*p)[2], double (*n)[2], double* mu, unsigned k) {\n"
                              '  double s = 0; printf("the tool talks\\n");\n'
                              "  for (unsigned a = 0; a < k; ++a) { if (mu[a] == 9) abort(); s += mu[a]; }\n"
                              "  return s >= 3; }\n"
                              "int main(int argc, char** argv) { return peer_run(fake, argc > 1 ? 2 : 3); }\n")
    subprocess.run([cc, "-O1", "-Wall", "-Werror", "-I", COMMON, str(d / "fake.c"), "-o", str(d / "fake")], check=True)
    return str(d / "fake")


def contacts_with_mu(tmp_path, mus):
    # Cones of mu = tan(half angle): edges (1, m), (1, -m) give mu = m.
    return write(tmp_path, "c.txt", "".join(f"{k} 0 1 {m} 1 -{m}\n" for k, m in enumerate(mus)))


def test_driver_lists_every_fc_triple_and_pair_and_keeps_stdout_clean(tmp_path, fake_driver):
    path = contacts_with_mu(tmp_path, [0, 1, 2, 1])
    run = lambda *a: subprocess.run([os.path.join(COMMON, "run_driver.sh"), path, fake_driver, *a],
                                    capture_output=True, text=True)
    r = run()
    assert r.returncode == 0 and r.stdout == "0 1 2\n0 2 3\n1 2 3\n"  # the tool's own prints went to stderr
    assert r.stderr.count("the tool talks") == 4
    r = run("2")
    assert r.returncode == 0 and r.stdout == "1 2\n2 3\n"  # pairs: mu 1 + 2


def test_run_driver_passes_the_tools_abort_on_as_a_signal(tmp_path, fake_driver):
    # The first triple with mu 9 aborts: what was found before it is printed, and the caller sees
    # SIGABRT itself (exec), as `suite run` names it: "signal 6: Aborted".
    path = contacts_with_mu(tmp_path, [1, 1, 1, 9])
    r = subprocess.run([os.path.join(COMMON, "run_driver.sh"), path, fake_driver], capture_output=True, text=True)
    assert r.returncode == -6
    assert r.stdout == "0 1 2\n"
    bad = write(tmp_path, "bad.txt", "0 0 1\n")
    r = subprocess.run([os.path.join(COMMON, "run_driver.sh"), bad, fake_driver], capture_output=True, text=True)
    assert r.returncode == 2 and r.stdout == "" and "bad.txt:1: 3 fields" in r.stderr
