// exactgrasp quality: the exact Ferrari–Canny epsilon of one grasp (docs/quality.md), its enclosure
// and its closest facet.
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp_options.hpp"
#include "io.hpp"
#include "quality_options.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/quality_draw.hpp"

namespace exactgrasp::cli {

void declare_quality_options(Args& args, const std::string& metric_option) {
  args.option(metric_option);
  args.option_pair("--center");
  args.option("--torque-scale");
  args.option("--torque-scaling");
  args.option("--normalise");
  args.option("--digits");
}

bool has_quality_options(const Args& args, const std::string& metric_option) {
  for (const std::string o : {metric_option.c_str(), "--center", "--torque-scale", "--torque-scaling", "--normalise", "--digits"})
    if (args.value(o)) return true;
  return false;
}

QualityParams quality_options(const Args& args, const std::string& metric_option) {
  QualityParams p;
  if (auto m = args.value(metric_option)) {
    if (*m == "L1") p.metric = QualityMetric::L1;
    else if (*m == "Linf") p.metric = QualityMetric::Linf;
    else throw UsageError(metric_option + " is L1 or Linf, got '" + *m + "'");
  }
  if (auto c = args.value("--center")) {
    const auto sp = c->find(' ');
    p.center = {parse_rational(c->substr(0, sp), Where{"<command line>", 0, 0, "--center X"}),
                parse_rational(c->substr(sp + 1), Where{"<command line>", 0, 0, "--center Y"})};
  }
  const auto ts = args.value("--torque-scale"), tg = args.value("--torque-scaling");
  if (ts && tg) throw UsageError("--torque-scale R divides the torque, --torque-scaling S multiplies it: give one");
  if (ts && *ts == "max-radius") {
    p.max_radius = true;
  } else if (ts) {
    p.torque_scale = parse_rational(*ts, Where{"<command line>", 0, 0, "--torque-scale"});
    if (sgn(p.torque_scale) <= 0) throw UsageError("--torque-scale needs R > 0 (or max-radius), got '" + *ts + "'");
  } else if (tg) {
    const Q s = parse_rational(*tg, Where{"<command line>", 0, 0, "--torque-scaling"});
    if (sgn(s) <= 0) throw UsageError("--torque-scaling needs S > 0, got '" + *tg + "'");
    p.torque_scale = 1 / s;
  }
  if (auto n = args.value("--normalise")) {
    if (*n == "normal") p.normalisation = ForceNormalisation::UnitNormal;
    else if (*n == "edge") p.normalisation = ForceNormalisation::UnitEdge;
    else if (*n == "none") p.normalisation = ForceNormalisation::None;
    else throw UsageError("--normalise is normal, edge or none, got '" + *n + "'");
  }
  if (auto d = args.value("--digits")) {
    if (d->empty() || d->size() > 4 || d->find_first_not_of("0123456789") != std::string::npos ||
        std::stoi(*d) > 1000)
      throw UsageError("--digits needs an integer from 0 to 1000, got '" + *d + "'");
    p.digits = std::stoi(*d);
  }
  return p;
}

int cmd_quality(Args& args) {
  declare_grasp_format(args);
  declare_quality_options(args);
  args.flag("--json");
  args.option("--draw");
  args.parse();
  args.expect_positionals(2, 9, "CONTACTS i [j ...] (1 to 8 contacts)");
  const QualityParams params = quality_options(args);
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const std::size_t arity = args.positionals().size() - 1;
  if (params.metric == QualityMetric::Linf && arity > 8) throw UsageError("--metric Linf: at most 8 contacts");
  const ReportFormat format = grasp_format(args, set, arity);
  const unsigned base = format.one_based ? 1 : 0;
  // The indices are read as a one-line grasp list: the same rules and messages as a file's.
  std::string line;
  for (std::size_t k = 1; k < args.positionals().size(); ++k) line += (k > 1 ? " " : "") + args.positionals()[k];
  ReportReader reader(std::string_view(line), "<command line>", set, format);
  if (!reader.next()) throw UsageError("quality needs the grasp's contacts: CONTACTS i [j ...]");
  const Grasp grasp(reader.indices(), reader.indices() + arity);
  if (params.max_radius && sgn(max_radius_squared(set, params.center)) == 0)
    throw UsageError("--torque-scale max-radius: every contact is at the center (radius 0)");
  const Quality q = grasp_quality(set, grasp, params);

  std::string g;
  for (auto c : grasp) g += (g.empty() ? "" : " ") + std::to_string(std::uint64_t{c} + base);
  std::vector<std::string> facet;
  if (q.fc)
    for (auto k : q.facet) facet.push_back(quality_point_name(grasp, params.metric, k, base));
  const std::string lower = fixed_decimal(q.lower, params.digits), upper = fixed_decimal(q.upper, params.digits);
  // --draw FILE.svg: the wrench space with the inscribed ball, written atomically before stdout
  if (auto path = args.value("--draw")) {
    if (path->empty()) throw UsageError("--draw needs a file name (FILE.svg)");
    QualityDrawOptions d;
    d.index_base = base;
    d.title = "quality " + std::string(metric_name(params.metric)) + " of grasp " + g + " (" + args.positionals()[0] + ")";
    AtomicFile f(*path);
    f.stream() << draw_quality_svg(set, grasp, params, q, d);
    f.commit();
  }
  if (args.has("--json")) {
    nlohmann::json out;
    out["format"] = "exactgrasp-quality/1";
    out["index_base"] = base;
    nlohmann::json ga = nlohmann::json::array();
    for (auto c : grasp) ga.push_back(std::uint64_t{c} + base);
    out["grasp"] = ga;
    out["metric"] = metric_name(params.metric);
    out["center"] = {params.center.x.get_str(), params.center.y.get_str()};
    out["torque_scale"] = params.max_radius ? std::string("max-radius") : params.torque_scale.get_str();
    out["normalise"] = normalisation_name(params.normalisation);
    out["digits"] = params.digits;
    out["fc"] = q.fc;
    out["rational"] = q.rational;
    out["eps2"] = q.rational ? nlohmann::json(q.eps2.get_str()) : nlohmann::json(nullptr);
    out["eps"] = q.eps ? nlohmann::json(q.eps->get_str()) : nlohmann::json(nullptr);
    out["lower"] = lower;
    out["upper"] = upper;
    out["eps_decimal"] = to_decimal(Q((q.lower + q.upper) / 2));
    out["facet"] = facet;
    if (q.fc && q.rational) {
      out["facet_normal"] = {q.normal.x.get_str(), q.normal.y.get_str(), q.normal.t.get_str()};
      out["facet_offset"] = q.offset.get_str();
    } else {
      out["facet_normal"] = nullptr;
      out["facet_offset"] = nullptr;
    }
    std::cout << out.dump(1) << "\n";
  } else {
    std::string s = "quality " + std::string(metric_name(params.metric)) + " (~" + to_decimal(Q((q.lower + q.upper) / 2)) + ")\n";
    if (q.rational) s += "eps^2 " + q.eps2.get_str() + "\n";
    if (q.eps) s += "eps " + q.eps->get_str() + "\n";
    s += "eps in [" + lower + ", " + upper + "]" +
         (q.rational ? "" : ": certified by exact algebraic comparisons (the wrenches need square roots)") + "\n";
    s += "grasp " + g + ": " + (q.fc ? "force closure" : "not force closure (eps = 0)") + "\n";
    s += "parameters " + quality_parameters_text(params) + "\n";
    if (q.fc) {
      s += "closest facet " + facet[0] + ", " + facet[1] + ", " + facet[2];
      if (q.rational)
        s += " on the plane (" + q.normal.x.get_str() + ", " + q.normal.y.get_str() + ", " + q.normal.t.get_str() +
             ").w = " + q.offset.get_str();
      s += "\n";
    }
    std::cout << s;
  }
  std::cout.flush();
  if (!std::cout) throw UsageError("error writing to standard output");
  return 0;
}

}  // namespace exactgrasp::cli
