// enumerate, certify, check, verify: the commands of spec/formats.md.
#include <charconv>
#include <iostream>

#include "cli.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fast/double_brute.hpp"
#include "exactgrasp/verify/certificate_io.hpp"
#include "exactgrasp/verify/checker.hpp"
#include "exactgrasp/verify/grasp_list.hpp"
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp::cli {
namespace {

// Writes canonical grasp lines ("i j k\n") through a buffer.
class GraspOut {
 public:
  explicit GraspOut(std::ostream& os) : os_(os) {}
  ~GraspOut() { flush(); }
  void put(std::initializer_list<std::uint32_t> g) {
    if (buf_.size() > (1u << 16)) flush();
    bool first = true;
    for (auto c : g) {
      if (!first) buf_.push_back(' ');
      first = false;
      char tmp[16];
      auto r = std::to_chars(tmp, tmp + sizeof tmp, c);
      buf_.append(tmp, r.ptr);
    }
    buf_.push_back('\n');
  }
  void flush() {
    os_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

 private:
  std::ostream& os_;
  std::string buf_;
};

// Runs `body` on stdout, or on an atomically written file if -o was given.
template <class F>
void with_output(const Args& args, F&& body) {
  if (auto path = args.value("-o")) {
    AtomicFile f(*path);
    body(f.stream());
    f.commit();
  } else {
    body(std::cout);
    std::cout.flush();
  }
}

std::vector<ReportedGrasp> load_grasps(const std::string& path, std::size_t arity, std::size_t n) {
  std::vector<ReportedGrasp> out;
  for (auto& g : read_grasp_file(path, arity, n).grasps) out.push_back({g.indices, g.line});
  return out;
}

int enumerate(Args& args) {
  args.flag("--pairs");
  args.option("--engine");
  args.option("--tolerance");
  args.option("-o");
  args.parse();
  args.expect_positionals(1, 1, "CONTACTS");
  const std::string engine = args.value("--engine").value_or("brute");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const bool pairs = args.has("--pairs");
  if (engine == "brute") {
    const WrenchTable table(set);
    with_output(args, [&](std::ostream& os) {
      GraspOut out(os);
      if (pairs)
        for (const auto& [j, k] : fc_pairs(table)) out.put({j, k});
      else
        for_each_fc_triple(table, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { out.put({i, j, k}); });
    });
    return 0;
  }
  if (engine == "double-brute") {
    double tol = 0;
    if (auto t = args.value("--tolerance")) {
      const Q q = parse_rational(*t, Where{"<command line>", 0, 0, "--tolerance"});
      if (sgn(q) < 0) throw UsageError("--tolerance must be >= 0");
      tol = q.get_d();
    }
    with_output(args, [&](std::ostream& os) {
      GraspOut out(os);
      if (pairs)
        for (const auto& [j, k] : fast::double_fc_pairs(set, tol)) out.put({j, k});
      else
        for (const auto& [i, j, k] : fast::double_fc_triples(set, tol)) out.put({i, j, k});
    });
    return 0;
  }
  if (engine == "exact" || engine == "fast")
    throw UsageError("engine '" + engine + "' is not built yet; use --engine brute (the exact oracle)");
  throw UsageError("unknown engine '" + engine + "' (expected exact, fast, brute or double-brute)");
}

int certify(Args& args) {
  args.flag("--pairs");
  args.option("-o");
  args.parse();
  args.expect_positionals(1, 2, "CONTACTS [GRASPS]");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const std::size_t arity = args.has("--pairs") ? 2 : 3;
  std::vector<Grasp> grasps;
  if (args.positionals().size() == 2) {
    for (auto& g : load_grasps(args.positionals()[1], arity, set.size())) grasps.push_back(g.grasp);
  } else {
    const auto n = static_cast<std::uint32_t>(set.size());
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j) {
        if (arity == 2) {
          grasps.push_back({i, j});
          continue;
        }
        for (std::uint32_t k = j + 1; k < n; ++k) grasps.push_back({i, j, k});
      }
  }
  with_output(args, [&](std::ostream& os) {
    for (const auto& g : grasps) os << certificate_json_line(certify(set, g)) << '\n';
  });
  return 0;
}

int check(Args& args) {
  args.parse();
  args.expect_positionals(2, 2, "CONTACTS CERTIFICATES");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const std::string& path = args.positionals()[1];
  const auto certs = read_certificates(read_file(path), path, set.size());
  std::size_t fails = 0;
  std::string report;
  for (std::size_t k = 0; k < certs.size(); ++k) {
    const std::string why = check_certificate(set, certs[k]);
    if (why.empty()) continue;
    ++fails;
    std::string g;
    for (auto c : certs[k].grasp) g += " " + std::to_string(c);
    report += "fails" + g + ": " + why + "\n";
  }
  std::cout << "certificates " << certs.size() << " hold " << certs.size() - fails << " fail " << fails
            << "\n"
            << report;
  return fails ? 1 : 0;
}

int verify(Args& args) {
  args.flag("--pairs");
  args.parse();
  args.expect_positionals(2, 2, "CONTACTS GRASPS");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const std::size_t arity = args.has("--pairs") ? 2 : 3;
  const auto reported = load_grasps(args.positionals()[1], arity, set.size());
  const VerifyReport r = verify_grasps(set, reported, arity);
  auto& os = std::cout;
  os << "missing " << r.missing << " extra " << r.extra << " agree " << r.agree << "\n";
  for (const auto& d : r.differences) {
    os << (d.missing ? "missing" : "extra");
    for (auto c : d.grasp) os << ' ' << c;
    os << '\n';
    for (const auto& line : d.reasons) os << "  " << line << '\n';
  }
  for (const auto& d : r.duplicates) {
    os << "duplicate";
    for (auto c : d.grasp) os << ' ' << c;
    os << "\n  listed on lines";
    for (std::size_t k = 0; k < d.lines.size(); ++k) os << (k ? ", " : " ") << d.lines[k];
    os << '\n';
  }
  return r.missing || r.extra ? 1 : 0;
}

}  // namespace

int cmd_enumerate(Args& a) { return enumerate(a); }
int cmd_certify(Args& a) { return certify(a); }
int cmd_check(Args& a) { return check(a); }
int cmd_verify(Args& a) { return verify(a); }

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
