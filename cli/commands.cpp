// The command table: name, summary, --help text, entry point of every subcommand.
#include "cli.hpp"

namespace exactgrasp::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"enumerate", "print every force-closure triple (or pair) of a contact set",
       "usage: exactgrasp enumerate [--engine brute|double-brute] [--tolerance T] [--pairs] [-o FILE] CONTACTS\n\n"
       "Prints the canonical grasp list (spec/formats.md) of all force-closure triples of\n"
       "CONTACTS (.json, or .txt/.csv plain text), or with --pairs of all FC pairs.\n\n"
       "  --engine brute         the exact brute-force oracle (default): O(n^3) filtered exact tests\n"
       "  --engine double-brute  the same test in plain doubles, |det| <= T counted as 0 (a peer to\n"
       "                         compare against; not trusted). --tolerance T, default 0\n"
       "  --engine exact|fast    the output-sensitive engines (not built yet)\n"
       "  -o FILE                write FILE atomically instead of stdout\n\n"
       "Exit status: 0 success, 2 bad input or usage.\n",
       cmd_enumerate},
      {"verify", "diff a grasp list from any implementation against the exact truth",
       "usage: exactgrasp verify [--pairs] CONTACTS GRASPS\n\n"
       "Compares GRASPS (one grasp per line, 0-based contact indices; spec/formats.md) with\n"
       "the exact set of force-closure triples (--pairs: FC pairs) of CONTACTS.\n"
       "Output: 'missing M extra E agree A', then for each difference a line 'missing i j k'\n"
       "or 'extra i j k' followed by indented lines that explain it: for an extra grasp its\n"
       "separating plane and the wrenches on it (degenerate when three or more lie on it),\n"
       "for a missing grasp its smallest force-closure margin. Grasps listed twice follow as\n"
       "'duplicate i j k' with their line numbers.\n\n"
       "Exit status: 0 iff M = E = 0; 1 if there are differences; 2 bad input or usage.\n",
       cmd_verify},
      {"certify", "write a certificate (proof of FC or not FC) for each grasp",
       "usage: exactgrasp certify [--pairs] [-o CERTS] CONTACTS [GRASPS]\n\n"
       "Writes one JSON-lines certificate (spec/formats.md) per grasp of GRASPS, or for every\n"
       "triple (--pairs: every pair) of CONTACTS if GRASPS is omitted: for an FC grasp strictly\n"
       "positive lambdas with sum lambda*w = 0 and three independent basis wrenches; for a\n"
       "non-FC grasp a normal v with v.w >= 0 for all its wrenches. -o writes atomically.\n\n"
       "Exit status: 0 success, 2 bad input or usage.\n",
       cmd_certify},
      {"check", "re-check certificates with nothing but exact arithmetic",
       "usage: exactgrasp check CONTACTS CERTIFICATES\n\n"
       "Re-derives each grasp's boundary wrenches from CONTACTS and checks each certificate\n"
       "exactly (the checker is independent of the oracle: verify/src/checker.cpp).\n"
       "Output: 'certificates N hold H fail F', then 'fails i j k: reason' per failure.\n\n"
       "Exit status: 0 iff every certificate holds; 1 otherwise; 2 bad input or usage.\n",
       cmd_check},
      {"demo", "run the main job on an embedded example and show what the tool is for",
       "usage: exactgrasp demo\n\n"
       "Enumerates the force-closure triples of an embedded degenerate contact set exactly,\n"
       "compares a typical floating-point implementation against that truth, and certifies and\n"
       "re-checks the answer.\n",
       cmd_demo},
  };
  return table;
}

}  // namespace exactgrasp::cli
