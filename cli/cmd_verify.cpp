// exactgrasp verify: the diff of any implementation's grasp list against the exact truth.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <system_error>

#include "io.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/draw.hpp"
#include "exactgrasp/verify/grasp_list.hpp"
#include "exactgrasp/verify/html_report.hpp"
#include "exactgrasp/verify/report_reader.hpp"
#include "exactgrasp/verify/report_writer.hpp"
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp::cli {

namespace {

std::size_t count_option(const Args& args, const std::string& name, std::size_t fallback) {
  const auto v = args.value(name);
  if (!v) return fallback;
  if (v->empty() || v->size() > 18 || v->find_first_not_of("0123456789") != std::string::npos)
    throw UsageError(name + " needs a non-negative integer, got '" + *v + "'");
  return static_cast<std::size_t>(std::stoull(*v));
}

}  // namespace

// The grasp-list options shared with `draw --grasp`.
void declare_grasp_format(Args& args) {
  args.flag("--header");
  args.flag("--one-based");
  args.flag("--ids");
  args.option("--columns");
}

ReportFormat grasp_format(const Args& args, const ContactSet& set, std::size_t arity) {
  ReportFormat f;
  f.arity = arity;
  f.header = args.has("--header");
  f.one_based = args.has("--one-based");
  f.ids = args.has("--ids");
  if (f.ids && f.one_based) throw UsageError("--ids and --one-based exclude each other");
  if (f.ids && std::none_of(set.contacts.begin(), set.contacts.end(), [](const Contact& c) { return !c.id.empty(); }))
    throw UsageError("--ids: no contact of the contact set has an id");
  if (auto c = args.value("--columns")) f.columns = parse_column_list(*c);
  return f;
}

int cmd_verify(Args& args) {
  args.flag("--pairs");
  args.flag("--json");
  args.option("--max-explained");
  args.option("--certificates");
  args.option("--draw");
  args.option("--html");
  declare_grasp_format(args);
  args.flag("--as-double");
  args.parse();
  args.expect_positionals(2, 2, "CONTACTS GRASPS");
  const std::size_t max_explained = count_option(args, "--max-explained", 1000);
  const std::string& contacts_path = args.positionals()[0];
  const std::string& grasps_path = args.positionals()[1];
  const ContactSet set = read_contact_file(contacts_path, ReadOptions{args.has("--as-double")});
  const std::size_t arity = args.has("--pairs") ? 2 : 3;
  const ReportFormat format = grasp_format(args, set, arity);
  std::optional<std::filesystem::path> draw_dir;
  if (auto d = args.value("--draw")) {
    draw_dir = *d;
    std::error_code ec;
    if (std::filesystem::exists(*draw_dir, ec) && !std::filesystem::is_directory(*draw_dir, ec))
      throw UsageError("--draw: '" + *d + "' exists and is not a directory");
  }

  // Every input error is found here, before anything is written.
  Verification v(set, arity, max_explained);
  {
    ReportReader reader(grasps_path, set, format);
    while (reader.next()) v.add(reader.indices(), reader.line());
  }
  v.finish();
  if (v.wants_second_pass()) {
    ReportReader reader(grasps_path, set, format);
    while (reader.next()) v.note_line(reader.indices(), reader.line());
  }

  if (auto path = args.value("--certificates")) {
    AtomicFile f(*path);
    write_certificates(f.stream(), v);
    f.commit();
  }
  if (draw_dir) {
    std::error_code ec;
    std::filesystem::create_directories(*draw_dir, ec);
    if (ec) throw UsageError("--draw: cannot create the directory '" + draw_dir->string() + "': " + ec.message());
  }
  ReportOptions opt;
  opt.max_explained = max_explained;
  opt.contacts_name = contacts_path;
  opt.grasps_name = grasps_path;
  if (auto path = args.value("--html")) {
    AtomicFile f(*path);
    HtmlOptions html;
    html.index_base = format.one_based ? 1 : 0;
    write_html_report(f.stream(), v, opt, html);
    f.commit();
  }
  ExplainedHook hook;
  if (draw_dir) {
    hook = [&](const GraspExplanation& e, bool missing) {
      std::string name = missing ? "missing" : "extra";
      for (auto c : e.grasp) name += "-" + std::to_string(c);
      DrawOptions d;
      d.grasp = e.grasp;
      d.explanation = &e;
      d.title = (missing ? "missing" : "extra") + std::string(" ") + format_grasp(e.grasp);
      if (!d.title.empty() && d.title.back() == '\n') d.title.pop_back();
      d.title += " (" + contacts_path + ")";
      AtomicFile f((*draw_dir / (name + ".svg")).string());
      f.stream() << draw_svg(set, d);
      f.commit();
    };
  }
  if (args.has("--json"))
    write_json_report(std::cout, v, opt, hook);
  else
    write_text_report(std::cout, v, opt, hook);
  std::cout.flush();
  check_stream(std::cout);
  return v.counts().missing || v.counts().extra ? 1 : 0;
}

}  // namespace exactgrasp::cli
