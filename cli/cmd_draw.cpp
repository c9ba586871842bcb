// exactgrasp draw: an SVG picture of a contact set, one grasp and the witness of its verdict.
#include <iostream>

#include "io.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/draw.hpp"
#include "exactgrasp/verify/report_reader.hpp"
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp::cli {

int cmd_draw(Args& args) {
  args.option("--grasp");
  args.option("-o");
  args.flag("--one-based");
  args.flag("--ids");
  args.parse();
  args.expect_positionals(1, 1, "CONTACTS");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  DrawOptions opt;
  opt.index_base = args.has("--one-based") ? 1 : 0;
  opt.title = args.positionals()[0] + ": " + std::to_string(set.size()) + " contacts";
  std::optional<GraspExplanation> ex;
  if (auto g = args.value("--grasp")) {
    // The grasp is read as a one-line grasp list (same rules, same messages), of 2 or 3 contacts.
    std::size_t fields = 0;
    bool in_field = false;
    for (char c : *g) {
      const bool sep = c == ',' || c == ' ' || c == '\t';
      if (!sep && !in_field) ++fields;
      in_field = !sep;
    }
    if (fields < 2 || fields > 3) throw UsageError("--grasp needs 2 or 3 contacts, as in --grasp 0,3,4");
    ReportFormat f;
    f.arity = fields;
    f.one_based = args.has("--one-based");
    f.ids = args.has("--ids");
    ReportReader reader(std::string_view(*g), "--grasp", set, f);
    if (!reader.next()) throw UsageError("--grasp needs 2 or 3 contacts, as in --grasp 0,3,4");
    const Grasp grasp(reader.indices(), reader.indices() + fields);
    ex = explain_grasp(set, grasp, f.one_based ? 1 : 0);
    opt.grasp = grasp;
    opt.explanation = &*ex;
    std::string t;
    for (auto c : grasp) t += (t.empty() ? "" : " ") + std::to_string(std::uint64_t{c} + opt.index_base);
    opt.title += "; grasp " + t + (ex->fc ? ": force closure" : ": not force closure");
  }
  with_output(args, [&](std::ostream& os) { os << draw_svg(set, opt); });
  if (!args.value("-o") && !std::cout) throw UsageError("error writing the picture to standard output");
  return 0;
}

}  // namespace exactgrasp::cli
