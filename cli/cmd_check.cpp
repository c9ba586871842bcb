// exactgrasp check
#include <algorithm>
#include <map>

#include "io.hpp"
#include "quality_options.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/certificate_io.hpp"
#include "exactgrasp/verify/checker.hpp"
#include "exactgrasp/verify/grasp_list.hpp"
#include "exactgrasp/verify/quality_certificates.hpp"

namespace exactgrasp::cli {

namespace {

std::string grasp_text(const Grasp& g) {
  std::string s;
  for (auto c : g) s += " " + std::to_string(c);
  return s;
}

// check --complete keeps a byte per grasp (complete_check_bytes): the most contacts whose table
// fits in --max-memory (default: physical memory) and in the core's 2^20, and why, for the reader
// to refuse the first contact too many at its line, before the table is allocated.
void complete_bound(const Args& args, std::size_t arity, ReadOptions& read) {
  const MemoryLimit limit = memory_limit(args);
  std::size_t lo = 0, hi = kCompleteMaxContacts;  // the largest n with bytes(n) <= limit, by bisection
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo + 1) / 2;
    if (complete_check_bytes(mid, arity) <= limit.bytes) lo = mid;
    else hi = mid - 1;
  }
  read.max_contacts = lo;
  if (lo == kCompleteMaxContacts) {
    read.max_contacts_reason = "check --complete takes at most 2^20 contacts (the checker's core)";
    return;
  }
  read.max_contacts_reason = std::to_string(lo + 1) + " contacts would need " +
                             std::to_string(complete_check_bytes(lo + 1, arity)) + " bytes for check --complete's table (a byte per " +
                             (arity == 2 ? "pair, C(n, 2)" : "triple, C(n, 3)") + ", plus 1), more than the " + limit.named() +
                             " of " + std::to_string(limit.bytes) + " bytes; raise --max-memory if the machine has more";
}

// The claim on eps² (--claim-eps2, --at-least-eps2, --at-most-eps2: exactly one).
std::pair<EpsClaim, Q> quality_claim(const Args& args) {
  std::optional<std::pair<EpsClaim, Q>> claim;
  for (const auto& [option, kind] : {std::pair{"--claim-eps2", EpsClaim::Equal}, {"--at-least-eps2", EpsClaim::AtLeast},
                                     {"--at-most-eps2", EpsClaim::AtMost}})
    if (auto v = args.value(option)) {
      if (claim) throw UsageError("--claim-eps2, --at-least-eps2 and --at-most-eps2 exclude each other: give one");
      const Q q = parse_rational(*v, Where{"<command line>", 0, 0, option});
      if (sgn(q) < 0) throw UsageError(std::string(option) + " needs eps^2 >= 0, got '" + *v + "'");
      claim = std::pair{kind, q};
    }
  if (!claim) throw UsageError("--quality checks a claim on eps^2: give --claim-eps2 Q, --at-least-eps2 Q or --at-most-eps2 Q");
  return *claim;
}

// check --quality: quality certificates (docs/formats.md "Quality certificates"), every line
// through the standalone checker's core, the metric, its parameters and the claim the user's.
int check_quality(const Args& args, const ContactSet& set, std::size_t arity) {
  if (args.value("--digits")) throw UsageError("--digits sets a decimal enclosure; a quality certificate is exact: no --digits");
  const QualityParams p = quality_options(args, "--quality");
  const auto [kind, value] = quality_claim(args);
  const std::string& path = args.positionals()[1];
  const QualityCertificateCheck r =
      check_quality_certificates(set, arity, p, kind, value, read_file(path), path, args.positionals()[0]);
  if (r.refused) {
    std::cout << "refused: the certificates are for '" << quote_excerpt(r.header, 200) << "', but '" << r.expected_header
              << "' is claimed\nabout " << r.about << "\n";
    return 1;
  }
  for (const auto& [line, why] : r.failures) std::cout << "fails line " << line << ": " << why << "\n";
  if (r.fails > r.failures.size()) std::cout << "... and " << r.fails - r.failures.size() << " more failures\n";
  std::cout << "certificates " << r.lines << " hold " << r.lines - r.fails << " fail " << r.fails << "\n";
  if (r.lines == 0) std::cout << "no certificates: nothing is proved\n";
  std::cout << "about " << r.about << "\n";
  return r.ok() ? 0 : 1;
}

}  // namespace

int cmd_check(Args& args) {
  args.flag("--pairs");
  args.flag("--triples");
  args.flag("--complete");
  args.option("--max-memory");
  declare_spatial_options(args);
  declare_quality_options(args, "--quality");
  for (const char* o : {"--claim-eps2", "--at-least-eps2", "--at-most-eps2"}) args.option(o);
  args.parse();
  args.expect_positionals(2, 3, "CONTACTS CERTIFICATES [GRASPS]");
  if (args.value("--quality") || has_quality_options(args, "--quality") || args.value("--claim-eps2") ||
      args.value("--at-least-eps2") || args.value("--at-most-eps2")) {
    if (!args.value("--quality")) throw UsageError("quality parameters and claims need --quality L1|Linf");
    if (args.has("--complete") || args.positionals().size() != 2 || args.value("--max-memory"))
      throw UsageError("--quality checks quality certificates: CONTACTS CERTIFICATES, no --complete");
    if (spatial_input(args, args.positionals()[0])) throw UsageError("--quality: quality certificates are planar; the contact set is spatial");
    if (args.has("--pairs") && args.has("--triples")) throw UsageError("--pairs and --triples exclude each other");
    return check_quality(args, read_contact_file(args.positionals()[0]), args.has("--pairs") ? 2 : 3);
  }
  if (spatial_input(args, args.positionals()[0])) return spatial_check(args);
  const bool complete = args.has("--complete");
  if (args.positionals().size() == 3 && !complete)
    throw UsageError("a grasp list (GRASPS) is compared with a complete proof only: add --complete");
  if (args.has("--pairs") && args.has("--triples")) throw UsageError("--pairs and --triples exclude each other");
  if (args.value("--max-memory") && !complete)
    throw UsageError("--max-memory bounds the table of --complete: add --complete");
  ReadOptions read;
  if (complete) complete_bound(args, args.has("--pairs") ? 2 : 3, read);
  const ContactSet set = read_contact_file(args.positionals()[0], read);
  const std::string& path = args.positionals()[1];
  const auto certs = read_certificates(read_file(path), path, set.size());
  // What is claimed comes from the user, never from the file: triples (the default, --triples)
  // or pairs (--pairs). Every grasp has that arity (a cover lists any number of contacts).
  const std::size_t arity = args.has("--pairs") ? 2 : 3;
  std::map<Grasp, std::size_t> first_line;
  std::string repeated;
  for (const auto& c : certs) {
    if (c.cover) continue;
    if (c.grasp.size() != arity)
      throw InputError(Where{path, c.line, 1, "grasp"},
                       "a grasp of " + std::to_string(c.grasp.size()) + " contact(s); expected " +
                           (arity == 2 ? "2 (--pairs)" : "3 (triples, the default; --pairs for pairs)"));
    Grasp g = c.grasp;
    std::sort(g.begin(), g.end());
    auto [at, fresh] = first_line.emplace(g, c.line);
    if (!fresh) repeated += "repeated" + grasp_text(g) + ": lines " + std::to_string(at->second) + ", " +
                            std::to_string(c.line) + "\n";
  }
  const std::string about = claim_text(set, arity);
  if (complete) {
    std::vector<std::pair<Grasp, std::size_t>> list;
    if (args.positionals().size() == 3)
      for (auto& g : read_grasp_file(args.positionals()[2], arity, set.size()).grasps)
        list.emplace_back(Grasp(g.indices.begin(), g.indices.end()), g.line);
    const CompleteCheck r = check_complete(set, certs, arity, args.positionals().size() == 3 ? &list : nullptr);
    std::cout << "certificates " << r.certificates << " hold " << r.certificates - r.fails << " fail " << r.fails << "\n";
    for (const auto& f : r.failures) std::cout << f << "\n";
    if (r.fails > r.failures.size()) std::cout << "... and " << r.fails - r.failures.size() << " more failures\n";
    std::cout << "grasps " << r.grasps << " proved fc " << r.fc << " not-fc " << r.not_fc << "\n";
    if (!r.incomplete.empty())
      std::cout << "incomplete: " << r.incomplete << " (about " << about << ")\n";
    else if (r.fails)  // the lines that hold prove every grasp, but a failing line is no proof
      std::cout << "not a proof: " << r.fails << " of its lines fail (about " << about << ")\n";
    else
      std::cout << "complete" << (list.empty() && args.positionals().size() < 3 ? "" : ": the grasp list is exactly the FC set")
                << " (about " << about << ")\n";
    return r.fails || !r.incomplete.empty() ? 1 : 0;
  }
  // Every line through the standalone checker's core (proofcheck/check_core.c).
  const std::vector<std::string> why = check_certificates(set, certs, arity);
  std::size_t fails = 0;
  std::string report;
  for (std::size_t k = 0; k < certs.size(); ++k) {
    if (why[k].empty()) continue;
    ++fails;
    report += (certs[k].cover ? "fails cover" : "fails") + grasp_text(certs[k].grasp) + ": " + why[k] + "\n";
  }
  std::cout << "certificates " << certs.size() << " hold " << certs.size() - fails << " fail " << fails << "\n"
            << report << repeated;
  if (certs.empty()) std::cout << "no certificates: nothing is proved\n";
  std::cout << "about " << about << "\n";  // the last line: what the verdict is about
  return fails || certs.empty() ? 1 : 0;
}

}  // namespace exactgrasp::cli
