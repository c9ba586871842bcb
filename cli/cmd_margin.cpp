// exactgrasp margin: the exact margin of one grasp, or of every grasp of a list in its order (to
// check a planner's quality ranking).
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp_options.hpp"
#include "io.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/report_writer.hpp"

namespace exactgrasp::cli {

int cmd_margin(Args& args) {
  declare_grasp_format(args);
  args.flag("--pairs");
  args.flag("--json");
  args.option("--grasps");
  args.parse();
  const bool from_file = args.value("--grasps").has_value();
  if (from_file)
    args.expect_positionals(1, 1, "CONTACTS (with --grasps FILE)");
  else
    args.expect_positionals(3, 4, "CONTACTS i j [k]");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const std::size_t arity = from_file ? (args.has("--pairs") ? 2 : 3) : args.positionals().size() - 1;
  const ReportFormat format = grasp_format(args, set, arity);
  const unsigned base = format.one_based ? 1 : 0;

  std::vector<ListedGrasp> listed;
  if (from_file) {
    ReportReader reader(*args.value("--grasps"), set, format);
    while (reader.next()) listed.push_back({Grasp(reader.indices(), reader.indices() + arity), reader.line()});
  } else {
    // The indices are read as a one-line grasp list: the same rules and messages as a file's.
    std::string line;
    for (std::size_t k = 1; k < args.positionals().size(); ++k) line += (k > 1 ? " " : "") + args.positionals()[k];
    ReportReader reader(std::string_view(line), "<command line>", set, format);
    if (!reader.next()) throw UsageError("margin needs the grasp's contacts: CONTACTS i j [k]");
    listed.push_back({Grasp(reader.indices(), reader.indices() + arity), 0});
  }

  const auto grasp_text = [&](const Grasp& g) {
    std::string s;
    for (auto c : g) s += (s.empty() ? "" : " ") + std::to_string(std::uint64_t{c} + base);
    return s;
  };
  std::vector<Q> margins;
  std::vector<Wrench> directions;
  for (const auto& l : listed) {
    Wrench v;
    margins.push_back(grasp_margin(set, l.grasp, &v));
    directions.push_back(v);
  }
  const auto vec = [](const Wrench& v) { return nlohmann::json::array({v.x.get_str(), v.y.get_str(), v.t.get_str()}); };
  if (args.has("--json")) {
    nlohmann::json out;
    out["format"] = "exactgrasp-margin/1";
    out["index_base"] = base;
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t k = 0; k < listed.size(); ++k) {
      nlohmann::json r;
      nlohmann::json g = nlohmann::json::array();
      for (auto c : listed[k].grasp) g.push_back(std::uint64_t{c} + base);
      r["grasp"] = g;
      if (from_file) r["line"] = listed[k].line;
      r["fc"] = sgn(margins[k]) > 0;
      r["margin"] = margins[k].get_str();
      r["margin_decimal"] = to_decimal(margins[k]);
      r["direction"] = vec(directions[k]);
      rows.push_back(r);
    }
    out["margins"] = rows;
    if (from_file) out["ranking"] = ranking_text(margins, listed);
    std::cout << out.dump(1) << "\n";
  } else if (!from_file) {
    const Q& m = margins[0];
    const Wrench& v = directions[0];
    std::cout << "margin " << m.get_str() << " (~" << to_decimal(m) << ")\n"
              << "grasp " << grasp_text(listed[0].grasp) << ": "
              << (sgn(m) > 0 ? "force closure" : sgn(m) == 0 ? "not force closure (exactly on the boundary)"
                                                             : "not force closure")
              << "\n"
              << (sgn(m) > 0 ? "weakest direction" : "best separating direction") << " v = (" << v.x.get_str()
              << ", " << v.y.get_str() << ", " << v.t.get_str() << "): the most opposing wrench w has -v.w/|w|_1 = "
              << "the margin\n";
  } else {
    std::string buf;
    for (std::size_t k = 0; k < listed.size(); ++k)
      buf += "listed " + grasp_text(listed[k].grasp) + "  margin " + margins[k].get_str() + " (~" +
             to_decimal(margins[k]) + ") line " + std::to_string(listed[k].line) + "\n";
    buf += "ranking " + ranking_text(margins, listed) + "\n";
    std::cout << buf;
  }
  std::cout.flush();
  if (!std::cout) throw UsageError("error writing to standard output");
  return 0;
}

}  // namespace exactgrasp::cli
