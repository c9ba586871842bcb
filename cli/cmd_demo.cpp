// exactgrasp demo: the main job on an embedded degenerate example.
#include <chrono>
#include <iostream>

#include "cli.hpp"
#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fast/double_brute.hpp"
#include "exactgrasp/verify/checker.hpp"
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp::cli {
namespace {

// A 3/10 x 2/10 box sampled every 1/10 with μ = 1/2 (decimal input: not representable in
// binary), a triangle whose corner cones are exactly its interior angles, a contact moved by
// 1e-13 off an exactly degenerate position, and a cone edge passing exactly through a contact.
constexpr const char* kExample = R"(# exactgrasp demo contact set: x y nx ny mu   or   x y lx ly rx ry
# a 0.3 x 0.2 box sampled every 0.1, axis-aligned inward normals, mu = 1/2
0.1 0   0 1  1/2
0.2 0   0 1  1/2
0.3 0.1 -1 0 1/2
0.2 0.2 0 -1 1/2
0.1 0.2 0 -1 1/2
0   0.1 1 0  1/2
# a triangle (1,0) (1.4,0) (1,0.3): each cone is exactly the interior angle at its corner
1   0     0 1      1 0
1.4 0     -1 0     -0.4 0.3
1   0.3   0.4 -0.3 0 -1
# a contact 1e-13 below the line y = 0.1 through contacts 2 and 5, mu = 1
0.15 0.0999999999999999 0 1 1
# two facing contacts; the cone edge of the second (slope 1/10) passes exactly through the first
0.2 0.1    1 0  1/3
0.5 0.13  -1 0  1/10
)";

}  // namespace

int cmd_demo(Args& args) {
  args.flag("--print-example");
  args.parse();
  args.expect_positionals(0, 0, "no arguments");
  if (args.has("--print-example")) {
    std::cout << kExample;
    return 0;
  }
  const ContactSet set = read_contacts(kExample, "<demo>.txt");
  auto& os = std::cout;
  os << "exactgrasp demo: " << set.size()
     << " contacts: a 0.3 x 0.2 box sampled every 0.1 with mu = 1/2, a triangle whose\n"
        "corner cones are exactly its interior angles, a contact 1e-13 off a degenerate spot, and a\n"
        "cone edge passing exactly through another contact.\n"
        "The contact set: exactgrasp demo --print-example > demo.txt\n\n";

  const auto t0 = std::chrono::steady_clock::now();
  const WrenchTable table(set);
  std::vector<ReportedGrasp> truth;
  EngineStats es;
  exact_fc_triples(table, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
    truth.push_back({{i, j, k}, 0});
  }, &es);
  const auto pairs = exact_fc_pairs(table);
  std::size_t brute_count = 0;
  for_each_fc_triple(table, [&](std::uint32_t, std::uint32_t, std::uint32_t) { ++brute_count; });
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  os << "1. The exact truth (exactgrasp enumerate demo.txt): " << truth.size() << " force-closure triples and "
     << pairs.size() << " FC pairs of " << set.size() * (set.size() - 1) * (set.size() - 2) / 6
     << " triples, in " << ms << " ms (the exact brute force, testing every triple, agrees: "
     << brute_count << ").\n   " << es.found[EngineStats::kSpan] + es.found[EngineStats::kOnPlane]
     << " of them the engine reached through degenerate incidences (a cone edge through a contact)\n"
     << "   and settled with the exact test;\n"
     << "   every sign is exact: " << table.stats.exact
     << " needed exact integer arithmetic, the floating-point filters proved the rest.\n\n";

  os << "2. What a typical floating-point implementation reports, diffed against the truth\n"
        "   (exactgrasp verify demo.txt theirs.txt):\n";
  for (double tol : {0.0, 1e-9}) {
    std::vector<ReportedGrasp> theirs;
    for (const auto& g : fast::double_fc_triples(set, tol)) theirs.push_back({{g[0], g[1], g[2]}, 0});
    const VerifyReport r = verify_grasps(set, theirs, 3);
    os << "\n   doubles, relative |det| <= " << tol << " counted as zero:  missing " << r.missing << " extra " << r.extra
       << " agree " << r.agree << "\n";
    std::size_t shown = 0;
    for (const auto& d : r.differences) {
      if (shown++ == 3) {
        os << "     ... (" << r.differences.size() - 3 << " more)\n";
        break;
      }
      os << "     " << (d.missing ? "missing" : "extra");
      for (auto c : d.grasp) os << ' ' << c;
      os << '\n';
      for (const auto& line : d.reasons) os << "       " << line << '\n';
    }
  }

  os << "\n3. Certificates (exactgrasp certify demo.txt -o certs.jsonl; exactgrasp check demo.txt certs.jsonl):\n";
  std::size_t held = 0, total = 0;
  const auto n = static_cast<std::uint32_t>(set.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k) {
        ++total;
        held += check_certificate(set, certify(set, {i, j, k})).empty();
      }
  os << "   " << total << " certificates (FC: positive lambdas with sum lambda*w = 0; not FC: a separating\n"
     << "   plane), re-checked by the independent checker: " << held << " hold.\n";
  return held == total ? 0 : 3;
}

}  // namespace exactgrasp::cli
