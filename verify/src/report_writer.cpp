#include "exactgrasp/verify/report_writer.hpp"

#include <algorithm>

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/certificate_io.hpp"

namespace exactgrasp {
namespace {

void put_grasp(std::string& buf, const std::uint32_t* g, std::size_t arity, char sep, unsigned base) {
  for (std::size_t a = 0; a < arity; ++a) {
    if (a) buf += sep;
    buf += std::to_string(std::uint64_t{g[a]} + base);
  }
}

// A JSON string; names from the file system need not be UTF-8: ill-formed bytes become U+FFFD.
std::string json_str(const std::string& s) { return nlohmann::json(valid_utf8(s)).dump(); }

void flush_if_big(std::ostream& os, std::string& buf) {
  if (buf.size() > (1u << 16)) {
    os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
    buf.clear();
  }
}

std::string kind_word(bool missing, bool tolerated) {
  return std::string(tolerated ? "tolerated-" : "") + (missing ? "missing" : "extra");
}

// The counts line: docs/formats.md's "missing M extra E agree A", then " unlisted U" (--subset)
// and " tolerated T" (a tolerance band) when those modes are on.
std::string counts_line(const Verification& v) {
  const VerifyCounts& c = v.counts();
  std::string s = "missing " + std::to_string(c.missing) + " extra " + std::to_string(c.extra) + " agree " +
                  std::to_string(c.agree);
  if (v.subset()) s += " unlisted " + std::to_string(c.unlisted);
  if (v.tolerance().active()) s += " tolerated " + std::to_string(c.tolerated_missing + c.tolerated_extra);
  return s + "\n";
}

// The margins of the listed grasps, in list order.
std::vector<Q> listed_margins(const Verification& v, const std::vector<ListedGrasp>& listed) {
  std::vector<Q> m;
  m.reserve(listed.size());
  for (const auto& l : listed) m.push_back(grasp_margin(v.set(), l.grasp));
  return m;
}

}  // namespace

void for_each_reported_difference(const Verification& v,
                                  const std::function<void(const std::uint32_t*, bool, std::uint64_t, bool)>& f) {
  const bool any_tolerated = v.counts().tolerated_missing + v.counts().tolerated_extra > 0;
  v.for_each_difference([&](const std::uint32_t* g, bool missing, std::uint64_t line) {
    if (!any_tolerated || !v.tolerated(g)) f(g, missing, line, false);
  });
  if (any_tolerated)
    v.for_each_difference([&](const std::uint32_t* g, bool missing, std::uint64_t line) {
      if (v.tolerated(g)) f(g, missing, line, true);
    });
}

std::string ranking_text(const std::vector<Q>& m, const std::vector<ListedGrasp>& listed) {
  std::size_t up = 0, first = 0;
  for (std::size_t k = 1; k < m.size(); ++k)
    if (m[k] > m[k - 1]) {
      if (!up) first = k;
      ++up;
    }
  if (!up) return "descending: no listed grasp has a larger margin than the one before it";
  return "not-descending: " + std::to_string(up) + " of " + std::to_string(m.size() - 1) +
         " consecutive pairs rise (first: line " + std::to_string(listed[first - 1].line) + " margin ~" +
         to_decimal(m[first - 1]) + ", then line " + std::to_string(listed[first].line) + " margin ~" +
         to_decimal(m[first]) + ")";
}

void ReasonSummary::add(const GraspExplanation& e, bool is_missing, bool tolerated) {
  auto& table = tolerated ? (is_missing ? tolerated_missing : tolerated_extra) : (is_missing ? missing : extra);
  Entry& x = table[e.key];
  x.reason = e.reason;
  ++x.count;
}

ReasonSummary write_text_report(std::ostream& os, const Verification& v, const ReportOptions& opt,
                                const ExplainedHook& hook) {
  const VerifyCounts& c = v.counts();
  const std::size_t arity = v.arity();
  const unsigned base = opt.index_base;
  ReasonSummary sum;
  std::string buf = counts_line(v);
  std::uint64_t explained = 0;
  for_each_reported_difference(v, [&](const std::uint32_t* g, bool missing, std::uint64_t line, bool tolerated) {
    buf += kind_word(missing, tolerated) + " ";
    put_grasp(buf, g, arity, ' ', base);
    buf += '\n';
    if (explained < opt.max_explained) {
      ++explained;
      const GraspExplanation e = explain_grasp(v.set(), Grasp(g, g + arity), base);
      const auto lines = explanation_lines(e, opt.conditions);
      for (std::size_t k = 0; k < lines.size(); ++k) {
        buf += "  " + lines[k] + "\n";
        if (k == 1 && tolerated) buf += "  tolerated: " + v.tolerance().describe() + "\n";
      }
      if (!missing) buf += "  listed on line " + std::to_string(line) + "\n";
      sum.add(e, missing, tolerated);
      if (hook) hook(e, missing);
    } else {
      ++sum.unexplained;
    }
    flush_if_big(os, buf);
  });
  const std::vector<Verification::Duplicate> dups = v.duplicates();
  for (const auto& d : dups) {
    buf += "duplicate";
    for (auto x : d.grasp) buf += " " + std::to_string(std::uint64_t{x} + base);
    buf += "\n  listed on lines";
    for (std::size_t k = 0; k < d.lines.size(); ++k) buf += (k ? ", " : " ") + std::to_string(d.lines[k]);
    if (d.lines.size() < d.times) buf += (d.lines.empty() ? " ... (" : ", ... (") + std::to_string(d.times) + " times)";
    buf += "\n";
  }
  if (c.duplicate_grasps > dups.size())
    buf += "duplicates-omitted " + std::to_string(c.duplicate_grasps - dups.size()) +
           ": grasps listed more than once and not shown above (at most " +
           std::to_string(v.max_detailed_duplicates()) + " FC and " + std::to_string(v.max_detailed_duplicates()) +
           " other ones are)\n";
  if (opt.margins) {
    const std::vector<Q> m = listed_margins(v, *opt.margins);
    for (std::size_t k = 0; k < m.size(); ++k) {
      buf += "listed";
      for (auto x : (*opt.margins)[k].grasp) buf += " " + std::to_string(std::uint64_t{x} + base);
      buf += "  margin " + m[k].get_str() + " (~" + to_decimal(m[k]) + ") line " +
             std::to_string((*opt.margins)[k].line) + "\n";
      flush_if_big(os, buf);
    }
    buf += "ranking " + ranking_text(m, *opt.margins) + "\n";
  }
  const std::uint64_t tolerated = c.tolerated_missing + c.tolerated_extra;
  if (c.missing + c.extra + tolerated > 0) {
    buf += "summary\n";
    buf += "  reported " + std::to_string(c.reported) + " lines, " + std::to_string(c.duplicate_lines) +
           " repeating an earlier line (" + std::to_string(c.duplicate_grasps) + " grasps listed more than once)\n";
    if (v.subset())
      buf += "  unlisted " + std::to_string(c.unlisted) + ": FC grasps not in the list (--subset: not counted)\n";
    for (const auto& [key, e] : sum.missing)
      buf += "  missing " + key + " " + std::to_string(e.count) + ": " + e.reason + "\n";
    for (const auto& [key, e] : sum.extra)
      buf += "  extra " + key + " " + std::to_string(e.count) + ": " + e.reason + "\n";
    for (const auto& [key, e] : sum.tolerated_missing)
      buf += "  tolerated-missing " + key + " " + std::to_string(e.count) + ": " + e.reason + "\n";
    for (const auto& [key, e] : sum.tolerated_extra)
      buf += "  tolerated-extra " + key + " " + std::to_string(e.count) + ": " + e.reason + "\n";
    if (tolerated)
      buf += "  tolerated " + std::to_string(tolerated) + ": " + v.tolerance().describe() +
             "; not counted as missing or extra\n";
    if (sum.unexplained)
      buf += "  unexplained " + std::to_string(sum.unexplained) + ": beyond --max-explained " +
             std::to_string(opt.max_explained) + "\n";
  }
  os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  return sum;
}

ReasonSummary write_json_report(std::ostream& os, const Verification& v, const ReportOptions& opt,
                                const ExplainedHook& hook) {
  const VerifyCounts& c = v.counts();
  const std::size_t arity = v.arity();
  const unsigned base = opt.index_base;
  const MarginTolerance& tol = v.tolerance();
  ReasonSummary sum;
  std::string buf;
  buf += "{\"format\": \"exactgrasp-verify/1\",\n \"contacts\": " + json_str(opt.contacts_name) +
         ", \"grasps\": " + json_str(opt.grasps_name) + ", \"arity\": " + std::to_string(arity) +
         ", \"index_base\": " + std::to_string(base) + ",\n \"missing\": " + std::to_string(c.missing) +
         ", \"extra\": " + std::to_string(c.extra) + ", \"agree\": " + std::to_string(c.agree) +
         ", \"reported\": " + std::to_string(c.reported) +
         ", \"duplicate_lines\": " + std::to_string(c.duplicate_lines) +
         ", \"duplicate_grasps\": " + std::to_string(c.duplicate_grasps) +
         ", \"max_explained\": " + std::to_string(opt.max_explained) +
         ",\n \"subset\": " + (v.subset() ? "true" : "false") + ", \"unlisted\": " + std::to_string(c.unlisted) +
         ", \"tolerance\": {\"margin\": " + (tol.band ? json_str(tol.band->get_str()) : std::string("null")) +
         ", \"zero\": " + (tol.zero ? "true" : "false") + "}" +
         ", \"tolerated_missing\": " + std::to_string(c.tolerated_missing) +
         ", \"tolerated_extra\": " + std::to_string(c.tolerated_extra) + ",\n \"differences\": [";
  std::uint64_t explained = 0;
  bool first = true;
  for_each_reported_difference(v, [&](const std::uint32_t* g, bool missing, std::uint64_t line, bool tolerated) {
    buf += first ? "\n  " : ",\n  ";
    first = false;
    buf += std::string("{\"kind\": \"") + (missing ? "missing" : "extra") + "\", \"tolerated\": " +
           (tolerated ? "true" : "false") + ", \"grasp\": [";
    put_grasp(buf, g, arity, ',', base);
    buf += "]";
    if (!missing) buf += ", \"line\": " + std::to_string(line);
    if (explained < opt.max_explained) {
      ++explained;
      const GraspExplanation e = explain_grasp(v.set(), Grasp(g, g + arity), base);
      buf += ", \"explained\": true, \"fc\": " + std::string(e.fc ? "true" : "false") + ", \"reason\": " +
             json_str(e.key) + ", \"text\": " + json_str(e.reason) + ", \"margin\": " + json_str(e.margin.get_str()) +
             ", \"margin_decimal\": " + json_str(to_decimal(e.margin)) + ", \"direction\": [" +
             json_str(e.direction.x.get_str()) + ", " + json_str(e.direction.y.get_str()) + ", " +
             json_str(e.direction.t.get_str()) + "]";
      if (e.plane)
        buf += ", \"normal\": [" + json_str(e.plane->x.get_str()) + ", " + json_str(e.plane->y.get_str()) + ", " +
               json_str(e.plane->t.get_str()) + "]";
      buf += ", \"details\": [";
      for (std::size_t k = 0; k < e.details.size(); ++k) buf += (k ? ", " : "") + json_str(e.details[k]);
      buf += "], \"conditions\": [";
      for (std::size_t k = 0; k < e.conditions.size(); ++k) buf += (k ? ", " : "") + json_str(e.conditions[k]);
      buf += "]}";
      sum.add(e, missing, tolerated);
      if (hook) hook(e, missing);
    } else {
      ++sum.unexplained;
      buf += ", \"explained\": false}";
    }
    flush_if_big(os, buf);
  });
  buf += first ? "],\n \"duplicates\": [" : "\n ],\n \"duplicates\": [";
  first = true;
  const std::vector<Verification::Duplicate> dups = v.duplicates();
  for (const auto& d : dups) {
    buf += first ? "\n  " : ",\n  ";
    first = false;
    buf += "{\"grasp\": [";
    put_grasp(buf, d.grasp.data(), arity, ',', base);
    buf += "], \"times\": " + std::to_string(d.times) + ", \"lines\": [";
    for (std::size_t k = 0; k < d.lines.size(); ++k) buf += (k ? "," : "") + std::to_string(d.lines[k]);
    buf += "]}";
  }
  buf += first ? "],\n" : "\n ],\n";
  const std::uint64_t omitted = c.duplicate_grasps - std::min<std::uint64_t>(c.duplicate_grasps, dups.size());
  buf += " \"duplicates_omitted\": " + std::to_string(omitted) + ",\n";
  if (opt.margins) {
    const std::vector<Q> m = listed_margins(v, *opt.margins);
    buf += " \"margins\": [";
    for (std::size_t k = 0; k < m.size(); ++k) {
      buf += k ? ",\n  " : "\n  ";
      buf += "{\"grasp\": [";
      put_grasp(buf, (*opt.margins)[k].grasp.data(), arity, ',', base);
      buf += "], \"line\": " + std::to_string((*opt.margins)[k].line) + ", \"margin\": " + json_str(m[k].get_str()) +
             ", \"margin_decimal\": " + json_str(to_decimal(m[k])) + "}";
      flush_if_big(os, buf);
    }
    buf += m.empty() ? "],\n" : "\n ],\n";
    buf += " \"ranking\": " + json_str(ranking_text(m, *opt.margins)) + ",\n";
  }
  if (opt.quality) buf += " \"quality\": " + *opt.quality + ",\n";
  const auto tally = [&](const std::map<std::string, ReasonSummary::Entry>& m) {
    std::string s = "[";
    bool f = true;
    for (const auto& [key, e] : m) {
      s += (f ? "" : ", ") + std::string("{\"reason\": ") + json_str(key) + ", \"count\": " + std::to_string(e.count) +
           ", \"text\": " + json_str(e.reason) + "}";
      f = false;
    }
    return s + "]";
  };
  buf += " \"summary\": {\"missing\": " + tally(sum.missing) + ",\n             \"extra\": " + tally(sum.extra) +
         ",\n             \"tolerated_missing\": " + tally(sum.tolerated_missing) +
         ",\n             \"tolerated_extra\": " + tally(sum.tolerated_extra) +
         ",\n             \"unexplained\": " + std::to_string(sum.unexplained) + "}\n}\n";
  os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  return sum;
}

std::uint64_t write_certificates(std::ostream& os, const Verification& v) {
  std::uint64_t count = 0;
  std::string buf;
  v.for_each_grasp([&](const std::uint32_t* g) {
    const Grasp grasp(g, g + v.arity());
    buf += certificate_json_line(certify(v.set(), grasp));
    buf += '\n';
    ++count;
    if (buf.size() > (1u << 16)) {
      os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  });
  os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  return count;
}

}  // namespace exactgrasp
