#include "exactgrasp/verify/report_writer.hpp"

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/verify/certificate_io.hpp"

namespace exactgrasp {
namespace {

void put_grasp(std::string& buf, const std::uint32_t* g, std::size_t arity, char sep) {
  for (std::size_t a = 0; a < arity; ++a) {
    if (a) buf += sep;
    buf += std::to_string(g[a]);
  }
}

std::string json_str(const std::string& s) { return nlohmann::json(s).dump(); }

}  // namespace

void ReasonSummary::add(const GraspExplanation& e, bool is_missing) {
  Entry& x = (is_missing ? missing : extra)[e.key];
  x.reason = e.reason;
  ++x.count;
}

ReasonSummary write_text_report(std::ostream& os, const Verification& v, const ReportOptions& opt,
                                const ExplainedHook& hook) {
  const VerifyCounts& c = v.counts();
  const std::size_t arity = v.arity();
  ReasonSummary sum;
  std::string buf;
  buf += "missing " + std::to_string(c.missing) + " extra " + std::to_string(c.extra) + " agree " +
         std::to_string(c.agree) + "\n";
  std::uint64_t explained = 0;
  v.for_each_difference([&](const std::uint32_t* g, bool missing, std::uint64_t line) {
    buf += missing ? "missing " : "extra ";
    put_grasp(buf, g, arity, ' ');
    buf += '\n';
    if (explained < opt.max_explained) {
      ++explained;
      const GraspExplanation e = explain_grasp(v.set(), Grasp(g, g + arity));
      for (const auto& l : explanation_lines(e)) buf += "  " + l + "\n";
      if (!missing) buf += "  listed on line " + std::to_string(line) + "\n";
      sum.add(e, missing);
      if (hook) hook(e, missing);
    } else {
      ++sum.unexplained;
    }
    if (buf.size() > (1u << 16)) {
      os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  });
  for (const auto& d : v.duplicates()) {
    buf += "duplicate";
    for (auto x : d.grasp) buf += " " + std::to_string(x);
    buf += "\n  listed on lines";
    for (std::size_t k = 0; k < d.lines.size(); ++k) buf += (k ? ", " : " ") + std::to_string(d.lines[k]);
    if (d.lines.size() < d.times) buf += (d.lines.empty() ? " ... (" : ", ... (") + std::to_string(d.times) + " times)";
    buf += "\n";
  }
  if (c.missing + c.extra > 0) {
    buf += "summary\n";
    buf += "  reported " + std::to_string(c.reported) + " lines, " + std::to_string(c.duplicate_lines) +
           " repeating an earlier line (" + std::to_string(c.duplicate_grasps) + " grasps listed more than once)\n";
    for (const auto& [key, e] : sum.missing)
      buf += "  missing " + key + " " + std::to_string(e.count) + ": " + e.reason + "\n";
    for (const auto& [key, e] : sum.extra)
      buf += "  extra " + key + " " + std::to_string(e.count) + ": " + e.reason + "\n";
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
  ReasonSummary sum;
  std::string buf;
  buf += "{\"format\": \"exactgrasp-verify/1\",\n \"contacts\": " + json_str(opt.contacts_name) +
         ", \"grasps\": " + json_str(opt.grasps_name) + ", \"arity\": " + std::to_string(arity) +
         ",\n \"missing\": " + std::to_string(c.missing) + ", \"extra\": " + std::to_string(c.extra) +
         ", \"agree\": " + std::to_string(c.agree) + ", \"reported\": " + std::to_string(c.reported) +
         ", \"duplicate_lines\": " + std::to_string(c.duplicate_lines) +
         ", \"duplicate_grasps\": " + std::to_string(c.duplicate_grasps) +
         ", \"max_explained\": " + std::to_string(opt.max_explained) + ",\n \"differences\": [";
  std::uint64_t explained = 0;
  bool first = true;
  v.for_each_difference([&](const std::uint32_t* g, bool missing, std::uint64_t line) {
    buf += first ? "\n  " : ",\n  ";
    first = false;
    buf += std::string("{\"kind\": \"") + (missing ? "missing" : "extra") + "\", \"grasp\": [";
    put_grasp(buf, g, arity, ',');
    buf += "]";
    if (!missing) buf += ", \"line\": " + std::to_string(line);
    if (explained < opt.max_explained) {
      ++explained;
      const GraspExplanation e = explain_grasp(v.set(), Grasp(g, g + arity));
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
      sum.add(e, missing);
      if (hook) hook(e, missing);
    } else {
      ++sum.unexplained;
      buf += ", \"explained\": false}";
    }
    if (buf.size() > (1u << 16)) {
      os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  });
  buf += first ? "],\n \"duplicates\": [" : "\n ],\n \"duplicates\": [";
  first = true;
  for (const auto& d : v.duplicates()) {
    buf += first ? "\n  " : ",\n  ";
    first = false;
    buf += "{\"grasp\": [";
    put_grasp(buf, d.grasp.data(), arity, ',');
    buf += "], \"times\": " + std::to_string(d.times) + ", \"lines\": [";
    for (std::size_t k = 0; k < d.lines.size(); ++k) buf += (k ? "," : "") + std::to_string(d.lines[k]);
    buf += "]}";
  }
  buf += first ? "],\n" : "\n ],\n";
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
