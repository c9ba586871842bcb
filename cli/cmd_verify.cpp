// exactgrasp verify: the diff of any implementation's grasp list against the exact truth.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <system_error>

#include "grasp_options.hpp"
#include "quality_options.hpp"
#include "io.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/draw.hpp"
#include "exactgrasp/verify/grasp_list.hpp"
#include "exactgrasp/verify/html_report.hpp"
#include "exactgrasp/verify/quality_check.hpp"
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

MarginTolerance tolerance_options(const Args& args) {
  MarginTolerance t;
  if (auto e = args.value("--tolerate-margin")) {
    const Q q = parse_rational(*e, Where{"<command line>", 0, 0, "--tolerate-margin"});
    if (sgn(q) < 0) throw UsageError("--tolerate-margin needs EPS >= 0 (a bound on |margin|), got '" + *e + "'");
    t.band = q;
  }
  t.zero = args.has("--tolerate-zero");
  return t;
}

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
  args.flag("--subset");
  args.flag("--margins");
  args.flag("--conditions");
  args.flag("--tolerate-zero");
  args.option("--tolerate-margin");
  args.option("--max-explained");
  args.option("--certificates");
  args.option("--draw");
  args.option("--html");
  declare_grasp_format(args);
  args.flag("--as-double");
  args.option("--quality-column");
  args.option("--tolerate-quality");
  declare_quality_options(args);
  declare_spatial_options(args);
  args.parse();
  args.expect_positionals(2, 2, "CONTACTS GRASPS");
  if (spatial_input(args, args.positionals()[0])) return spatial_verify(args);
  const std::size_t max_explained = count_option(args, "--max-explained", 1000);
  const std::string& contacts_path = args.positionals()[0];
  const std::string& grasps_path = args.positionals()[1];
  const ContactSet set = read_contact_file(contacts_path, ReadOptions{args.has("--as-double")});
  const std::size_t arity = args.has("--pairs") ? 2 : 3;
  ReportFormat format = grasp_format(args, set, arity);
  const MarginTolerance tolerance = tolerance_options(args);
  // --quality-column NAME: the planner's quality values against the exact eps (docs/formats.md)
  const auto quality_column = args.value("--quality-column");
  if (!quality_column && (args.value("--tolerate-quality") || has_quality_options(args)))
    throw UsageError("--tolerate-quality and the quality options go with --quality-column NAME");
  if (quality_column && format.columns.empty())
    throw UsageError("--quality-column needs --columns (the fields that hold the contact indices)");
  Q quality_tolerance = 0;
  QualityParams quality_params;
  if (quality_column) {
    format.value_column = *quality_column;
    if (format.value_column.empty()) throw UsageError("--quality-column needs a column name or number");
    quality_params = quality_options(args);
    if (auto e = args.value("--tolerate-quality")) {
      quality_tolerance = parse_rational(*e, Where{"<command line>", 0, 0, "--tolerate-quality"});
      if (sgn(quality_tolerance) < 0) throw UsageError("--tolerate-quality needs EPS >= 0, got '" + *e + "'");
    }
  }
  std::vector<ReportedQuality> reported_quality;
  const unsigned base = format.one_based ? 1 : 0;
  std::optional<std::filesystem::path> draw_dir;
  if (auto d = args.value("--draw")) {
    draw_dir = *d;
    std::error_code ec;
    if (std::filesystem::exists(*draw_dir, ec) && !std::filesystem::is_directory(*draw_dir, ec))
      throw UsageError("--draw: '" + *d + "' exists and is not a directory");
  }

  // Every input error is found here, before anything is written.
  Verification v(set, arity);  // at most 1000 duplicates shown (and as many not FC), the rest counted
  v.set_subset(args.has("--subset"));
  // A regular file is read twice if a grasp is listed twice (to name its first line, without
  // holding a line per grasp); anything else (a pipe, a FIFO, /dev/stdin) once, keeping the lines.
  std::error_code stat_ec;
  v.set_one_pass(!std::filesystem::is_regular_file(grasps_path, stat_ec));
  std::vector<ListedGrasp> listed;
  const bool margins = args.has("--margins");
  {
    ReportReader reader(grasps_path, set, format);
    while (reader.next()) {
      v.add(reader.indices(), reader.line());
      if (margins) listed.push_back({Grasp(reader.indices(), reader.indices() + arity), reader.line()});
      if (quality_column)
        reported_quality.push_back({Grasp(reader.indices(), reader.indices() + arity), reader.line(), reader.value()});
    }
  }
  v.finish();
  v.apply_tolerance(tolerance);
  if (v.wants_second_pass()) {
    ReportReader reader(grasps_path, set, format);
    while (reader.next()) v.note_line(reader.indices(), reader.line());
  }

  // The quality section, computed before anything is written (the text, JSON and HTML reports
  // show the same check).
  std::optional<QualityCheck> qc;
  std::string quality_json;
  if (quality_column) {
    qc = check_quality(set, std::move(reported_quality), quality_params, quality_tolerance);
    quality_json = quality_check_json(*qc, quality_params, quality_tolerance, base, *quality_column);
  }
  if (auto path = args.value("--certificates")) {
    AtomicFile f(*path);
    write_certificates(f.stream(), v);
    f.commit();
  }
  if (draw_dir) {
    std::error_code ec;
    std::filesystem::create_directories(*draw_dir, ec);
    if (ec) throw OutputError("cannot create directory '" + draw_dir->string() + "': " + ec.message());  // a write error
  }
  ReportOptions opt;
  opt.max_explained = max_explained;
  opt.contacts_name = contacts_path;
  opt.grasps_name = grasps_path;
  opt.index_base = base;
  opt.conditions = args.has("--conditions");
  if (margins) opt.margins = &listed;
  if (qc) opt.quality = &quality_json;
  if (auto path = args.value("--html")) {
    AtomicFile f(*path);
    HtmlOptions html;
    html.index_base = base;
    write_html_report(f.stream(), v, opt, html);
    f.commit();
  }
  ExplainedHook hook;
  if (draw_dir) {
    hook = [&](const GraspExplanation& e, bool missing) {
      const bool tolerated = v.tolerated(e.grasp.data());
      const std::string kind = std::string(tolerated ? "tolerated-" : "") + (missing ? "missing" : "extra");
      std::string name = kind, shown;
      for (auto c : e.grasp) {
        name += "-" + std::to_string(std::uint64_t{c} + base);
        shown += " " + std::to_string(std::uint64_t{c} + base);
      }
      DrawOptions d;
      d.grasp = e.grasp;
      d.explanation = &e;
      d.index_base = base;
      d.title = kind + shown;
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
  if (qc && !args.has("--json")) std::cout << quality_check_text(*qc, quality_params, quality_tolerance, base);
  const bool quality_off = qc && qc->off > 0;
  std::cout.flush();
  check_stream(std::cout);
  return v.counts().missing || v.counts().extra || quality_off ? 1 : 0;  // tolerated and unlisted do not count
}

}  // namespace exactgrasp::cli
