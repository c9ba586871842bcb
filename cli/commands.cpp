// The command table: name, summary, --help text, entry point of every subcommand.
#include "cli.hpp"

#include <string>

#include "exactgrasp/fast/engines.hpp"

namespace exactgrasp::cli {

namespace {

// enumerate --help: the engine lines and names come from the engine registry (engines.hpp).
const std::string& enumerate_help() {
  static const std::string text =
      "usage: exactgrasp enumerate [--engine " + engine_names(nullptr, "|", "|") + "] [--tolerance T] [--pairs]\n"
      "                           [--stats] [--stats-json FILE] [--shadow [--json]] [--as-double]\n"
      "                           [--count | --format F]\n"
      "                           [--one-based] [--threads N] [--shard K/N] [--progress] [--max-memory S]\n"
      "                           [--margins] [--c-sweep M] [--quality L1|Linf] [--top K]\n"
      "                           [--min-quality Q] [quality options] [-o FILE] CONTACTS\n\n"
      "Prints the canonical grasp list (docs/formats.md) of all force-closure triples of\n"
      "CONTACTS (.json, or .txt/.csv plain text), or with --pairs of all FC pairs.\n\n" +
      engine_help_lines(25) +
      "  --tolerance T          relative tolerance of fast (default 1e-12) and double-brute (default 0)\n"
      "  --stats                per case: candidates proposed, FC triples found, found by it alone;\n"
      "                         time per phase; how often exact arithmetic was needed (stderr)\n"
      "  --stats-json FILE      the same counters as one JSON object in FILE (written atomically)\n"
      "  --shadow [--json]      with --engine fast: run the exact conditions alongside it, decision by\n"
      "                         decision; print per decision how many were made and how many\n"
      "                         disagreed, the first disagreements, and the fast-vs-exact grasp\n"
      "                         difference (-o FILE still receives the fast grasp list); exit 1 if\n"
      "                         any decision disagreed\n"
      "  --c-sweep M            engine exact, how case (c) finds the wrenches of its arcs: scan, tree\n"
      "                         (halfplane range reporting on every arc) or adaptive (default: the\n"
      "                         tree where the arcs are long); the output is the same bytes\n"
      "  --as-double            round every input number to the nearest double first (MPFR, correctly\n"
      "                         rounded): tells \"my input was not what I thought\" from \"my\n"
      "                         arithmetic was wrong\"\n"
      "  --count                print only the number of grasps (no list): the FC-pair rows are counted,\n"
      "                         not written\n"
      "  --format text|bin|npy  text: canonical lines (default); bin: a 16-byte header (\"EXGRASP1\", u32\n"
      "                         arity, u32 n) then little-endian u32 indices; npy: a NumPy (K, 3) uint32\n"
      "                         array, np.load reads it (docs/formats.md)\n"
      "  --one-based            write indices from 1 (every format)\n"
      "  --threads N            anchors on N threads (default: all cores); the output is byte-identical\n"
      "                         to one thread's (exact and fast engines; the others run on one)\n"
      "  --shard K/N            only shard K (0-based) of N: anchors cut by the engine's cost model, so\n"
      "                         that shards 0..N-1 concatenated are the whole output (text and bin) and\n"
      "                         --count shards add up: for array jobs, e.g. SLURM's\n"
      "  --progress             a progress line on stderr (anchors, triples, rate, ETA) for runs over 2 s;\n"
      "                         on by default when stderr is a terminal (--no-progress turns it off)\n"
      "  --max-memory S         refuse input whose engine bitmaps (5n^2/4 bytes per thread) could exceed S\n"
      "                         (e.g. 512M, 24G; default: physical memory), at once, with exit 2\n"
      "  --margins              each line 'i j k MARGIN DECIMAL': the grasp's exact margin\n"
      "                         (docs/formats.md) and its decimal (verify --columns 1,2,3 reads it);\n"
      "                         text format only\n"
      "  --quality L1|Linf      each line 'i j k LOWER UPPER': the grasp's Ferrari-Canny epsilon, a\n"
      "                         certified enclosure (exact when LOWER = UPPER; docs/quality.md);\n"
      "                         with --center X Y, --torque-scale R|max-radius, --torque-scaling S,\n"
      "                         --normalise normal|edge|none, --digits D as for 'exactgrasp quality'\n"
      "  --min-quality Q        only the grasps with eps >= Q (exact comparison; implies --quality L1)\n"
      "  --top K                the K grasps of largest eps, best first, by exact comparison; ties in\n"
      "                         lexicographic order (implies --quality L1; no --shard)\n"
      "  -o FILE                write FILE atomically instead of stdout\n\n"
      "The " + engine_names(is_exact_engine, " and ") + " engines print the same list; " +
      engine_names(is_tolerant_engine, " and ") + " may differ from it\n"
      "on degenerate input (see 'exactgrasp verify').\n\n"
      "Spatial contact sets (7-field lines x y z nx ny nz mu, a header naming z, or JSON with\n"
      "3-component p; docs/formats.md \"Spatial contacts and grasps\") are decided in R^6:\n"
      "  --fingers K            grasps of K contacts (2 to 8; --pairs is 2, default 3)\n"
      "  --edges-count M        the pyramid's edge count of contacts that give none (default 4)\n\n"
      "Exit status: 0 success, 2 bad input or usage.\n";
  return text;
}
// fuzz --help: the engine names come from the engine registry.
const std::string& fuzz_help() {
  static const std::string text =
      "usage: exactgrasp fuzz [--family F[,F...]|list] [--engines T:R[,T:R...]] [--against CMD]\n"
      "                       [--seed S] (--runs N | --seconds T) [--jobs J] [--shard k/N] [--out DIR]\n"
      "                       [--max-n N] [--min-n N] [--tolerance T] [--timeout T] [--record N] [--keep N]\n"
      "                       [--no-shrink] [--shrink-budget N] [--fresh] [--quiet]\n"
      "                       [--tolerate-margin EPS] [--tolerate-zero]\n"
      "                       [--header] [--columns LIST] [--one-based]\n\n"
      "Generates contact sets that hit the algorithm's case conditions exactly (and near-degenerate\n"
      "copies), runs engine pairs on each and compares their FC triples and pairs (docs/fuzzing.md).\n\n"
      "  --family F       generator families, comma-separated (default all; 'list' prints them)\n"
      "  --engines T:R    test engine T against reference R (" + engine_names(is_exact_engine, ", ") + ", " +
      engine_names(is_tolerant_engine, ", ") + ", agree, cmd;\n"
      "                   exact@anchors, tree@anchors, brute@anchors: the triples of sampled anchors,\n"
      "                   for large n); default exact:brute. exact:brute must never differ; fast:exact may\n"
      "  --against CMD    also test an outside command against exact: {contacts} is replaced by the\n"
      "                   path of a JSON contact set ({contacts.txt}: plain text), stdout must be a\n"
      "                   grasp list; a crash, nonzero exit, timeout or unparsable output is a finding\n"
      "  --tolerate-margin EPS, --tolerate-zero   the outside command's tolerance band, as for verify:\n"
      "                   a difference whose exact normalised margin m has 0 < |m| <= EPS (m = 0 with\n"
      "                   --tolerate-zero) is counted as tolerated, not as a difference\n"
      "  --header, --columns LIST, --one-based    the command's output format, as verify's GRASPS\n"
      "                   (--one-based also numbers the notes and the log from 1); three unreadable\n"
      "                   answers with the same error stop the campaign (exit 2)\n"
      "  --timeout T      seconds per outside run (default 10)\n"
      "  --tolerance T    for " + engine_names(is_tolerant_engine, " and ") + " (default 0)\n"
      "  --seed S         campaign seed (default 1); case i is the same on every machine\n"
      "  --runs N         cases of the whole campaign (default 1000), or --seconds T of this run\n"
      "  --jobs J         worker threads (default 1)\n"
      "  --shard k/N      run the cases i = k (mod N), 0 <= k < N (array jobs)\n"
      "  --out DIR        corpus: each difference shrunk and written as DIR/FAMILY-HASH.{json,triples,\n"
      "                   pairs,note}, deduplicated; DIR/state-ID-k-of-N lets an interrupted campaign\n"
      "                   resume (--fresh ignores it)\n"
      "  --max-n N        contacts per case at most (default 8, at most 10000); --min-n at least\n"
      "                   (default 3); above a few hundred, compare the @anchors engines\n"
      "  --record N       differences of an expected-to-differ pair recorded per family (default 2)\n"
      "  --keep N         also record N cases per family that showed no difference (regression seeds)\n"
      "  --no-shrink      record cases as generated; --shrink-budget N engine runs per shrink\n"
      "  --quiet          no progress line on stderr\n\n"
      "Spatial tools: fuzz --spatial --against 'CMD {contacts}' [--fingers K] [--family A,B] [--seconds S]\n"
      "[--seed N] [--min-n N] [--max-n N] [--timeout T] [--out DIR]: the spatial families, each\n"
      "difference from the exact truth shrunk and written to DIR (docs/fuzzing.md \"Spatial tools\").\n\n"
      "Exit status: 0 no must-never-differ pair differed (exact:brute, cmd:exact); 1 one did\n"
      "(each such case is printed on stderr); 2 bad input or usage, the outside command's output\n"
      "is not in the expected format, or a corpus/state write failed (workers stopped, state\n"
      "kept); 128+N interrupted by signal N (130 Ctrl-C, 143 SIGTERM: state saved, --resume\n"
      "continues).\n";
  return text;
}
// suite --help: the engine names come from the engine registry.
const std::string& suite_help() {
  static const std::string text =
      "usage: exactgrasp suite list [--tags T[,T...]] [--case NAME[,NAME...]]\n"
      "       exactgrasp suite show NAME\n"
      "       exactgrasp suite run (--engine " + engine_names(nullptr, "|", "|") + " | --against 'CMD {contacts}')\n"
      "                            [--pairs] [--tags T,...] [--case NAME,...] [--jobs J] [--timeout T]\n"
      "                            [--tolerate-margin EPS] [--tolerate-zero] [--header] [--columns LIST]\n"
      "                            [--one-based] [--tolerance T] [--all-tags]\n"
      "                            [--json FILE] [--junit FILE] [--tap FILE] [--html FILE]\n"
      "       exactgrasp suite check [--tags T,...]\n"
      "       exactgrasp suite export DIR [--format json|text|csv] [--tags T,...]\n"
      "       exactgrasp suite build DIR [--source SRC] [--sample K] [--jobs J]\n"
      "every action also takes [--version v1] [--suite-dir DIR]\n\n"
      "The frozen, versioned degenerate-case conformance suite (docs/suite.md): about 1,000 contact\n"
      "sets of every generator family and degeneracy, each with its exact FC triples and pairs and\n"
      "complete proofs (exactgrasp-check accepts them), tagged. Loading checks the digest (the\n"
      "SHA-256 of SHA256SUMS, pinned per version) and every file's sum: a changed or unlisted file\n"
      "is refused, naming it (exit 2).\n\n"
      "  list             one case a line: NAME n=N triples=T pairs=P tags=T1,T2,...\n"
      "  show NAME        the case's files, contacts, triples and pairs\n"
      "  run              score a tool on every case: its FC triples (--pairs: pairs) against the\n"
      "                   suite's, as fuzz --against runs a command ({contacts}: a JSON contact set,\n"
      "                   {contacts.txt}: plain text; stdout a grasp list). Per case: pass, fail (with\n"
      "                   verify's reasons), tolerated, timeout, crash (a nonzero exit or a signal);\n"
      "                   then per tag (those with a case that did not pass; --all-tags: all) and\n"
      "                   'RESULT: pass P fail F tolerated T timeout O crash C of N in S s'\n"
      "  --engine NAME    a built-in engine as the tool (--tolerance T for the tolerant ones)\n"
      "  --tags T,...     only cases with every one of these tags; --case NAME,... only these\n"
      "  --jobs J         cases on J threads (default 1); --timeout T seconds per run (default 10)\n"
      "  --tolerate-margin EPS, --tolerate-zero, --header, --columns LIST, --one-based   as fuzz --against\n"
      "  --json FILE, --junit FILE, --tap FILE, --html FILE   the scorecard as JSON, JUnit XML, TAP 13\n"
      "                   or an HTML page (each written atomically)\n"
      "  check            every list against the exact engine and the brute force\n"
      "  export DIR       the cases for other tools: json (NAME.json, a contact file, and\n"
      "                   NAME.expected.json: tags, triples, pairs), text (the suite's files) or csv\n"
      "  build DIR        make the version from the generators, tests/regression (--source SRC, default\n"
      "                   the source tree) and the seed errata: byte-identical on every machine;\n"
      "                   --sample K builds every K-th case only (the reproducibility test)\n"
      "  --suite-dir DIR  where the versions are (default: $EXACTGRASP_SUITE_DIR, else the installed\n"
      "                   share/exactgrasp/suite beside bin/, else the source tree's suite/)\n\n"
      "Exit status: 0 every case passed or was tolerated (run), every list equal (check); 1 a case\n"
      "failed, timed out or crashed, or a list differs; 2 bad input or usage, a suite file that is\n"
      "not the frozen one, or an output that could not be written.\n";
  return text;
}
}  // namespace

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"enumerate", "print every force-closure triple (or pair) of a contact set",
       enumerate_help().c_str(),
       cmd_enumerate},
      {"verify", "diff a grasp list from any implementation against the exact truth, explained",
       "usage: exactgrasp verify [--pairs] [grasp-list options] [--tolerate-margin EPS] [--tolerate-zero]\n"
       "                         [--subset] [--margins] [--conditions] [--max-explained N] [--json]\n"
       "                         [--certificates FILE] [--draw DIR] [--html FILE] [--as-double]\n"
       "                         [--quality-column C [--tolerate-quality EPS] [quality options]]\n"
       "                         CONTACTS GRASPS\n\n"
       "Compares GRASPS (one grasp per line, 0-based contact indices; docs/formats.md) with\n"
       "the exact set of force-closure triples (--pairs: FC pairs) of CONTACTS.\n"
       "Output (grammar: docs/formats.md): 'missing M extra E agree A', then one line per\n"
       "difference in grasp order, 'missing i j k' or 'extra i j k', each followed by indented\n"
       "lines that explain it: 'reason KEY: ...' (on the force-closure boundary, exact zero\n"
       "triple products such as a cone edge through another contact, near the boundary, or a\n"
       "clear margin), 'margin EXACT (~DECIMAL)' (> 0 FC, 0 on the boundary, < 0 not FC), the\n"
       "separating plane and the wrenches on it, the exact zeros. Grasps listed twice follow as\n"
       "'duplicate i j k' with their lines; then a 'summary' by reason when M + E > 0.\n\n"
       "Grasp-list options (for CSV files other tools write):\n"
       "  --header            the first line names the columns (skipped)\n"
       "  --columns LIST      the fields holding the contacts, 1-based numbers or header names,\n"
       "                      e.g. --columns 2,3,4 or --columns i,j,k; other fields are ignored\n"
       "  --one-based         indices count from 1, in GRASPS and in every output (report, JSON,\n"
       "                      pictures); certificates stay 0-based (the proof format)\n"
       "  --ids               fields are contact ids (the 'id' of the contact set)\n"
       "For floating-point and top-k planners (docs/planners.md):\n"
       "  --tolerate-margin EPS  a difference whose exact margin m has 0 < |m| <= EPS is tolerated:\n"
       "                      listed as 'tolerated-missing'/'tolerated-extra', counted apart ('tolerated\n"
       "                      T' on the first line), not in M or E. EPS is exact (1e-9 = 1/10^9) and on\n"
       "                      the scale of the margin: the normalised margin of docs/formats.md, each\n"
       "                      wrench divided by |f_x|+|f_y|+|tau|, directions of max-norm 1\n"
       "  --tolerate-zero     also tolerate margin exactly 0 (grasps exactly on the FC boundary, which a\n"
       "                      planner counting 0 as FC reports); not tolerated unless asked\n"
       "  --subset            soundness only (top-k lists): every listed grasp must be FC; FC grasps\n"
       "                      not listed are counted as 'unlisted U' on the first line, not missing\n"
       "  --margins           after the report, every listed grasp in list order with its exact margin\n"
       "                      ('listed i j k  margin ...'), and whether the list is ranked by margin\n"
       "  --conditions        add the thesis algorithm's case conditions on their boundary (the\n"
       "                      algorithm author's view; 'exactgrasp explain' shows them all)\n"
       "  --quality-column C  (with --columns) field C (a number or header name) holds the planner's\n"
       "                      quality value: after the report, 'quality ... off N inversions I of P\n"
       "                      pairs', one 'quality-off' line per grasp with |value - eps| > EPS\n"
       "                      (--tolerate-quality, default 0), the exact eps of docs/quality.md\n"
       "                      (--metric, --center X Y, --torque-scale, --torque-scaling, --normalise,\n"
       "                      --digits as for 'exactgrasp quality'); any such grasp makes the exit 1;\n"
       "                      with --json a 'quality' object, with --html a reported-vs-exact table\n"
       "Reports:\n"
       "  --max-explained N   explain the first N differences (default 1000); all are listed\n"
       "  --json              one JSON document on stdout instead (docs/formats.md)\n"
       "  --certificates FILE a certificate (docs/formats.md) for every reported and every\n"
       "                      missing grasp, written atomically; re-check with 'exactgrasp check'\n"
       "  --draw DIR          an SVG picture per explained difference, DIR/missing-i-j-k.svg\n"
       "  --html FILE         one self-contained HTML page (written atomically): the summary by\n"
       "                      reason and a sortable, filterable table of the differences, each\n"
       "                      with its picture, margin, certificate and reason in words\n"
       "  --as-double         take the truth of CONTACTS with every number rounded to the nearest\n"
       "                      double (MPFR): if the differences vanish, the other tool's arithmetic\n"
       "                      was right and its input was not what you thought\n\n"
       "Spatial contact sets (7-field lines x y z nx ny nz mu, a header naming z, or JSON with\n"
       "3-component p; docs/formats.md \"Spatial contacts and grasps\") are decided in R^6:\n"
       "  --fingers K            grasps of K contacts (2 to 8; --pairs is 2, default 3)\n"
       "  --edges-count M        the pyramid's edge count of contacts that give none (default 4)\n\n"
       "Exit status: 0 iff M = E = 0; 1 if there are differences; 2 bad input or usage (tolerated\n"
       "and unlisted grasps are not differences).\n",
       cmd_verify},
      {"draw", "draw a contact set, its friction cones and one grasp with its witness (SVG)",
       "usage: exactgrasp draw [--grasp i,j,k] [--one-based | --ids] [-o FILE.svg] CONTACTS\n\n"
       "Writes an SVG picture of CONTACTS: every contact with its index (and id) and its\n"
       "friction cone as a wedge. With --grasp (2 or 3 contacts, as on a grasp-list line) the\n"
       "grasp is highlighted with its verdict and witness: for a grasp that is not FC the pivot\n"
       "of the separating plane and the friction-cone edge lines through it; the edge lines of\n"
       "exact zero triple products (e.g. a cone edge passing exactly through another contact);\n"
       "for an FC grasp its weakest pivot. -o writes FILE atomically (default: stdout).\n\n"
       "Exit status: 0 success, 2 bad input or usage.\n",
       cmd_draw},
      {"fuzz", "differential fuzzing of the engines (or your own tool) on degenerate contact sets",
       fuzz_help().c_str(),
       cmd_fuzz},
      {"suite", "the frozen degenerate-case conformance suite: list, show, run a tool on it, export",
       suite_help().c_str(),
       cmd_suite},
      {"explain", "which case condition of the thesis algorithm makes a triple FC, per anchor",
       "usage: exactgrasp explain [--json] [--stats] CONTACTS i j k\n\n"
       "For each anchor of the triple {i, j, k} (0-based) and each case of the thesis algorithm\n"
       "((a) fan crossing, (b1-i), (b1-ii), (b2-ii), (b2-iii) with A.1-A.4, (c)), whether its condition\n"
       "holds, with the witnessing wrenches, the conditions that sit exactly on their boundary\n"
       "(the exact ties), and the oracle's verdict with its certificate (docs/theory.md).\n"
       "--stats: per predicate, how often it was asked and how often the interval filter could\n"
       "not decide and exact GMP arithmetic ran (stderr).\n\n"
       "Exit status: 0 success, 2 bad input or usage.\n",
       cmd_explain},
      {"margin", "the exact margin of a grasp, or of every grasp of a list (a planner's ranking)",
       "usage: exactgrasp margin [--one-based | --ids] [--json] CONTACTS i j [k]\n"
       "       exactgrasp margin [--pairs] [grasp-list options] [--json] --grasps FILE CONTACTS\n\n"
       "Prints the exact margin of the grasp {i, j, k} (or the pair {i, j}): the normalised margin of\n"
       "docs/formats.md, > 0 iff force closure, 0 exactly on the boundary, < 0 strictly separated,\n"
       "with the direction v attaining it. With --grasps FILE, every grasp of the list in its order,\n"
       "'listed i j k  margin EXACT (~DECIMAL) line N', then 'ranking descending: ...' or\n"
       "'ranking not-descending: ...' (whether the list is sorted best first by margin).\n"
       "FILE is read as verify reads GRASPS (--header, --columns LIST, --one-based, --ids); with\n"
       "--one-based the output is 1-based too.\n\n"
       "Exit status: 0 success, 2 bad input or usage.\n",
       cmd_margin},
      {"quality", "the exact Ferrari-Canny epsilon of a grasp (eps_L1, eps_Linf; docs/quality.md)",
       "usage: exactgrasp quality [--metric L1|Linf] [--center X Y] [--torque-scale R|max-radius]\n"
       "                          [--torque-scaling S] [--normalise normal|edge|none] [--digits D]\n"
       "                          [--one-based | --ids] [--json] [--draw FILE.svg] CONTACTS i [j ...]\n\n"
       "Prints the Ferrari-Canny epsilon of the grasp (1 to 8 contacts): the radius of the largest\n"
       "origin-centred ball in its grasp wrench space, exactly (docs/quality.md). With rational\n"
       "wrenches 'eps^2 RATIONAL' (and 'eps RATIONAL' when it is one); always 'eps in [LOWER, UPPER]',\n"
       "a certified enclosure of width 10^-D (exact algebraic comparisons where a unit normal or edge\n"
       "needs a square root); then the grasp, the parameters and the closest facet.\n\n"
       "  --metric L1|Linf        L1 (default): the hull of the union of the contacts' boundary\n"
       "                          wrenches (GraspIt!'s L1, Dex-Net's ferrari_canny_L1); Linf: their\n"
       "                          Minkowski sum (each finger's force at most 1)\n"
       "  --center X Y            the torque reference point (default 0 0)\n"
       "  --torque-scale R        divide every torque by R > 0 (GraspIt!: the object's max radius;\n"
       "                          'max-radius': the largest distance from the center to a contact)\n"
       "  --torque-scaling S      multiply every torque by S > 0 (Dex-Net's torque_scaling)\n"
       "  --normalise N           normal (default): unit normal component; edge: unit-length edges;\n"
       "                          none: the edges as given (always rational)\n"
       "  --digits D              the enclosure's digits (default 20, at most 1000)\n"
       "  --json                  one JSON document (docs/formats.md \"quality\")\n"
       "  --draw FILE.svg         also write a picture: the wrench space in three projections with\n"
       "                          the inscribed ball (radius eps) and the closest facet\n\n"
       "Exit status: 0 success, 2 bad input or usage.\n",
       cmd_quality},
      {"certify", "write a certificate (proof of FC or not FC) for each grasp",
       "usage: exactgrasp certify [--pairs] [grasp-list options] [--complete] [--canonical]\n"
       "                         [--contacts-out FILE] [--shard K/N] [-o CERTS] CONTACTS [GRASPS]\n"
       "       exactgrasp certify --merge [--pairs] [-o PROOF] CONTACTS PART...\n\n"
       "Writes one JSON-lines certificate (docs/formats.md) per grasp of GRASPS, or for every\n"
       "triple (--pairs: every pair) of CONTACTS if GRASPS is omitted: for an FC grasp strictly\n"
       "positive lambdas with sum lambda*w = 0 and three independent basis wrenches; for a\n"
       "non-FC grasp a normal v with v.w >= 0 for all its wrenches. -o writes atomically.\n"
       "--complete: a complete proof instead: one line per FC grasp and a small cover of all\n"
       "others by planes ({\"contacts\": [...], \"fc\": false, \"normal\": v}); re-check it with\n"
       "'exactgrasp check --complete' or the standalone 'exactgrasp-check' (docs/verify.md).\n"
       "--canonical: write the canonical text form that exactgrasp-check reads.\n"
       "--contacts-out FILE: also write CONTACTS in canonical text form (x y lx ly rx ry).\n"
       "--shard K/N (with --complete): part K of N of a complete proof, for the grasps whose\n"
       "smallest index is in shard K's anchors (enumerate --shard's cut; array jobs).\n"
       "--merge: the parts (all JSON lines, or all canonical) joined into one complete proof:\n"
       "every FC line, then the covers that prove a grasp no other line proves.\n"
       "GRASPS is read as verify reads it: --header, --columns LIST, --one-based, --ids (the\n"
       "certificates' grasp arrays stay 0-based: the proof format that 'check' reads).\n\n"
       "Spatial contact sets (7-field lines x y z nx ny nz mu, a header naming z, or JSON with\n"
       "3-component p; docs/formats.md \"Spatial contacts and grasps\") are decided in R^6:\n"
       "  --fingers K            grasps of K contacts (2 to 8; --pairs is 2, default 3)\n"
       "  --edges-count M        the pyramid's edge count of contacts that give none (default 4)\n\n"
       "Exit status: 0 success, 2 bad input or usage.\n",
       cmd_certify},
      {"check", "re-check certificates with nothing but exact arithmetic",
       "usage: exactgrasp check [--triples | --pairs] CONTACTS CERTIFICATES\n"
       "       exactgrasp check --complete [--triples | --pairs] [--max-memory S] CONTACTS PROOF [GRASPS]\n\n"
       "Re-derives each grasp's boundary wrenches from CONTACTS and checks each certificate\n"
       "exactly, with the standalone checker's core (proofcheck/check_core.c, as exactgrasp-check).\n"
       "Output: 'certificates N hold H fail F', then 'fails i j k: reason' per failure and\n"
       "'repeated i j k: lines A, B' per grasp certified twice, and last 'about triples of N\n"
       "contacts, sha256 HEX'. What is claimed is yours: every grasp has 3 contacts (--triples,\n"
       "the default) or 2 (--pairs); another arity is an error (exit 2).\n"
       "--complete: PROOF must prove every grasp of CONTACTS FC or not FC exactly one way\n"
       "(checked by proofcheck/'s core, as exactgrasp-check does); with GRASPS, the list must be\n"
       "exactly the proved-FC set. Then 'grasps G proved fc F not-fc N' and 'complete' or\n"
       "'incomplete: grasp i j k ...' (the first problem). Its table takes a byte per grasp, C(n, 3)\n"
       "(C(n, 2)) bytes: a CONTACTS whose table exceeds --max-memory S (e.g. 512M, 24G; default:\n"
       "physical memory) is refused at its first contact too many, exit 2.\n\n"
       "Spatial contact sets (7-field lines x y z nx ny nz mu, a header naming z, or JSON with\n"
       "3-component p; docs/formats.md \"Spatial contacts and grasps\") are decided in R^6:\n"
       "  --fingers K            grasps of K contacts (2 to 8; --pairs is 2, default 3)\n"
       "  --edges-count M        the pyramid's edge count of contacts that give none (default 4)\n\n"
       "Exit status: 0 iff every certificate holds (--complete: and the proof is complete);\n"
       "1 otherwise, or no certificate at all; 2 bad input or usage.\n",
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
