// exactgrasp enumerate
#include "io.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fast/double_brute.hpp"

namespace exactgrasp::cli {

int cmd_enumerate(Args& args) {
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

}  // namespace exactgrasp::cli
