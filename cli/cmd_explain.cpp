// exactgrasp explain
#include <nlohmann/json.hpp>

#include "io.hpp"
#include "exactgrasp/exact/conditions_stats.hpp"
#include "exactgrasp/exact/explain.hpp"
#include "exactgrasp/exact/reader.hpp"

namespace exactgrasp::cli {

int cmd_explain(Args& args) {
  args.flag("--json");
  args.flag("--stats");
  args.parse();
  args.expect_positionals(4, 4, "CONTACTS i j k");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  std::uint32_t idx[3];
  for (int a = 0; a < 3; ++a) {
    const std::string& t = args.positionals()[static_cast<std::size_t>(1 + a)];
    const Where w{"<command line>", 0, 0, "contact index " + std::to_string(a + 1)};
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(w, "expected a 0-based contact index, got '" + quote_excerpt(t) + "'");
    const unsigned long v = std::stoul(t);
    if (v >= set.size())
      throw InputError(w, "contact index " + t + " is out of range (the set has " + std::to_string(set.size()) +
                              " contacts)");
    idx[a] = static_cast<std::uint32_t>(v);
  }
  if (idx[0] == idx[1] || idx[0] == idx[2] || idx[1] == idx[2])
    throw InputError(Where{"<command line>", 0, 0, "contact indices"}, "the three contacts must be distinct");
  predicate_stats().reset();
  const Explanation e = explain_triple(set, idx[0], idx[1], idx[2]);
  if (args.has("--stats")) std::cerr << predicate_stats().to_text();
  if (args.has("--json")) std::cout << to_json(e).dump(2) << "\n";
  else std::cout << to_text(e);
  return 0;
}

}  // namespace exactgrasp::cli
