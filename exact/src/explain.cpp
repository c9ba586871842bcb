#include "exactgrasp/exact/explain.hpp"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace exactgrasp {

std::string wrench_name(std::uint32_t idx) {
  return "w_" + std::to_string(idx / 2) + (idx % 2 ? "r" : "l");
}

namespace {

std::string grasp_text(const Grasp& g) {
  std::string s = "{";
  for (std::size_t k = 0; k < g.size(); ++k) s += (k ? "," : "") + std::to_string(g[k]);
  return s + "}";
}

std::string fan_name(std::uint32_t p, std::uint32_t q) {
  if (p / 2 == q / 2) return "F_" + std::to_string(p / 2);
  return "SPAN+{" + wrench_name(p) + ", " + wrench_name(q) + "}";
}

// Role placeholders → wrench names for one case instance.
std::map<std::string, std::string> roles(const CaseResult& c) {
  const std::uint32_t il = 2 * c.anchor, ir = il + 1;
  const bool al = c.version == Version::alpha;
  std::map<std::string, std::string> m;
  m["{a}"] = "−" + wrench_name(al ? il : ir);
  m["{b}"] = "−" + wrench_name(al ? ir : il);
  const auto& w = c.wrenches;
  auto set = [&](const char* k, std::size_t pos) {
    if (pos < w.size()) m[k] = wrench_name(w[pos]);
  };
  switch (c.kind) {
    case CaseKind::FanCrossing: set("{p}", 0); set("{q}", 1); break;
    case CaseKind::CaseB1i: set("{p}", 0); set("{q}", 1); set("{r}", 2); break;
    case CaseKind::CaseB1ii: set("{p}", 0); set("{q}", 1); set("{p'}", 2); set("{q'}", 3); break;
    case CaseKind::CaseB2ii: set("{p}", 0); set("{p'}", 1); set("{r}", 2); break;
    case CaseKind::CaseB2iii: set("{p}", 0); set("{p'}", 1); set("{q}", 2); set("{q'}", 3); break;
    case CaseKind::CaseC: set("{w0}", 0); set("{w1}", 1); set("{w2}", 2); set("{w3}", 3); break;
    case CaseKind::count_: break;
  }
  return m;
}

std::string substitute(std::string s, const std::map<std::string, std::string>& m) {
  // Longest placeholders first ({p'} before {p}).
  std::vector<std::pair<std::string, std::string>> v(m.begin(), m.end());
  std::sort(v.begin(), v.end(), [](const auto& x, const auto& y) { return x.first.size() > y.first.size(); });
  for (const auto& [k, val] : v)
    for (std::size_t pos; (pos = s.find(k)) != std::string::npos;) s.replace(pos, k.size(), val);
  return s;
}

// The seed notes speak of p, q, r, p', q' in the seed's letters; name them too.
std::string seed_note(const std::string& note, const CaseResult& c) {
  auto m = roles(c);
  std::string out = note;
  // Only annotate: "… (p = w_1l, q = w_1r, r = w_2l)".
  std::string legend;
  for (const char* k : {"{p}", "{q}", "{r}", "{p'}", "{q'}"}) {
    const auto it = m.find(k);
    if (it == m.end()) continue;
    const std::string letter = std::string(k).substr(1, std::string(k).size() - 2);
    if (note.find(letter) == std::string::npos) continue;
    legend += (legend.empty() ? "" : ", ") + letter + " = " + it->second;
  }
  if (!legend.empty()) out += " [" + legend + "]";
  return out;
}

std::string sentence(const CaseResult& c) {
  const auto m = roles(c);
  auto R = [&](const char* k) { return m.count(k) ? m.at(k) : std::string("?"); };
  const std::string anchor = "anchor " + std::to_string(c.anchor) +
                             (c.kind == CaseKind::FanCrossing ? std::string() : std::string(" (") + name(c.version) + ")");
  const std::string g = grasp_text(c.grasp);
  const auto& w = c.wrenches;
  switch (c.kind) {
    case CaseKind::FanCrossing:
      return anchor + ": −F_" + std::to_string(c.anchor) + " and " + fan_name(w[0], w[1]) +
             " cross properly, in a ray interior to both ((a)): " + g + " is force closure";
    case CaseKind::CaseB1i:
      return anchor + ": " + R("{a}") + " lies in the relative interior of " + fan_name(w[0], w[1]) +
             " (A.1, b1-i); " + R("{r}") + " lies strictly beyond the plane of " + fan_name(w[0], w[1]) +
             ", on the other side from " + R("{b}").substr(std::string("−").size()) + " (A.2): " + g +
             " is force closure";
    case CaseKind::CaseB1ii:
      return anchor + ": " + R("{a}") + " lies in the relative interior of the mixed fan " +
             fan_name(w[0], w[1]) + " (A.1, b1-ii); both pairing wrenches " + R("{p'}") + " and " +
             R("{q'}") + " lie strictly beyond its plane (A.2): " + g + " is force closure";
    case CaseKind::CaseB2ii:
      return anchor + ": " + R("{a}") + " coincides with " + R("{p}") + " (b2-ii); −" + R("{r}") +
             " lies in the open wedge spanned by F_" + std::to_string(c.anchor) + " ∪ F_" +
             std::to_string(w[0] / 2) + " (A.3): " + g + " is force closure";
    case CaseKind::CaseB2iii:
      return anchor + ": " + R("{a}") + " coincides with " + R("{p}") + " and " + R("{b}") +
             " with " + R("{q}") + " (b2-iii); their pairing wrenches " + R("{p'}") + " and " +
             R("{q'}") + " are antipodal and off the plane of F_" + std::to_string(c.anchor) +
             " (A.4): " + g + " is force closure";
    case CaseKind::CaseC:
      return anchor + ": " + R("{a}") + " lies in the interior of SPAN+(F_" + std::to_string(w[0] / 2) +
             " ∪ F_" + std::to_string(w[2] / 2) + ") ((c)): " + g + " is force closure";
    case CaseKind::count_: break;
  }
  return "";
}

CaseExplanation explain_case(const CaseResult& c) {
  CaseExplanation e;
  e.kind = c.kind;
  e.version = c.version;
  e.anchor = c.anchor;
  e.wrenches = c.wrenches;
  for (auto x : c.wrenches) e.wrench_names.push_back(wrench_name(x));
  e.grasp = c.grasp;
  e.holds = c.geometric;
  e.seed_holds = c.seed;
  e.has_frame = c.has_frame;
  e.on_boundary = c.on_boundary();
  e.sentence = sentence(c);
  const auto m = roles(c);
  for (const auto& a : c.atoms) {
    e.atoms.push_back(substitute(to_text(a), m));
    if (a.tight() || (c.geometric && a.need == Need::zero))
      e.tight.push_back(substitute(a.what, m) + (a.tight() ? " = 0 exactly" : " = 0 (holds by an exact equality)"));
  }
  for (const auto& n : c.notes) {
    e.seed_notes.push_back(seed_note(n.text, c));
    if (n.tight) e.tight.push_back(seed_note(n.text, c) + " exactly");
  }
  return e;
}

Grasp sorted3(std::uint32_t i, std::uint32_t j, std::uint32_t k) {
  Grasp g{i, j, k};
  std::sort(g.begin(), g.end());
  return g;
}

}  // namespace

Explanation explain_triple(const ContactSet& set, std::uint32_t i, std::uint32_t j, std::uint32_t k) {
  const Grasp g = sorted3(i, j, k);
  if (g[0] == g[1] || g[1] == g[2]) throw std::invalid_argument("explain_triple: repeated contact");
  if (g[2] >= set.size()) throw std::out_of_range("explain_triple: contact index out of range");
  Explanation e;
  e.triple = g;
  const auto w = boundary_wrenches(set);
  const auto cases = triple_cases(w, g[0], g[1], g[2], true);
  e.found = triple_found(cases);
  for (const auto& c : cases) {
    if (c.geometric) {
      e.holding.push_back(explain_case(c));
      e.reasons.push_back(e.holding.back().sentence);
      for (const auto& t : e.holding.back().tight)
        e.degenerate.push_back("holds on an exact equality — " + std::string(label(c.kind)) + ", anchor " +
                               std::to_string(c.anchor) + ": " + t);
    } else if (c.on_boundary()) {
      e.boundary.push_back(explain_case(c));
      std::string line = std::string("on its boundary — ") + label(c.kind) + " (" + name(c.version) +
                         "), anchor " + std::to_string(c.anchor) + " with";
      for (auto x : c.wrenches) line += " " + wrench_name(x);
      line += ":";
      for (const auto& t : e.boundary.back().tight) line += " " + t + ";";
      e.degenerate.push_back(line);
    }
  }
  e.certificate = certify(set, g);
  e.fc = e.certificate.fc;
  return e;
}

std::vector<std::string> boundary_notes(const ContactSet& set, std::uint32_t i, std::uint32_t j,
                                        std::uint32_t k) {
  return explain_triple(set, i, j, k).degenerate;
}

std::string to_text(const Explanation& e) {
  std::string s = "triple " + grasp_text(e.triple) + ": " + (e.fc ? "force closure" : "not force closure") +
                  " (brute-force oracle)\n";
  if (e.fc) {
    s += "  certificate: λ =";
    for (const auto& l : e.certificate.lambda) s += " " + l.get_str();
    s += " (basis";
    for (auto b : e.certificate.basis) s += " " + std::to_string(b);
    s += ")\n";
  } else {
    s += "  certificate: normal v = (" + e.certificate.normal.x.get_str() + ", " +
         e.certificate.normal.y.get_str() + ", " + e.certificate.normal.t.get_str() +
         ") with v·w ≥ 0 for every boundary wrench\n";
  }
  if (e.reasons.empty())
    s += "  no case condition holds\n";
  for (const auto& r : e.reasons) s += "  " + r + "\n";
  if (e.fc && !e.found) s += "  WARNING: FC but no case condition finds it (completeness gap)\n";
  if (!e.fc && e.found) s += "  ERROR: a case condition holds but the triple is not FC\n";
  for (const auto& d : e.degenerate) s += "  " + d + "\n";
  return s;
}

namespace {
nlohmann::json case_json(const CaseExplanation& c) {
  nlohmann::json j;
  j["case"] = label(c.kind);
  j["condition"] = name(c.kind);
  j["version"] = name(c.version);
  j["anchor"] = c.anchor;
  j["wrenches"] = c.wrench_names;
  j["grasp"] = c.grasp;
  j["holds"] = c.holds;
  j["seed_form_holds"] = c.seed_holds;
  j["has_frame"] = c.has_frame;
  j["on_boundary"] = c.on_boundary;
  j["sentence"] = c.sentence;
  j["atoms"] = c.atoms;
  j["seed_notes"] = c.seed_notes;
  j["exact_ties"] = c.tight;
  return j;
}
}  // namespace

nlohmann::json to_json(const Explanation& e) {
  nlohmann::json j;
  j["triple"] = e.triple;
  j["fc"] = e.fc;
  j["found_by_cases"] = e.found;
  nlohmann::json cert;
  cert["grasp"] = e.certificate.grasp;
  cert["fc"] = e.certificate.fc;
  if (e.certificate.fc) {
    cert["basis"] = e.certificate.basis;
    std::vector<std::string> l;
    for (const auto& x : e.certificate.lambda) l.push_back(x.get_str());
    cert["lambda"] = l;
  } else {
    cert["normal"] = {e.certificate.normal.x.get_str(), e.certificate.normal.y.get_str(),
                      e.certificate.normal.t.get_str()};
  }
  j["certificate"] = cert;
  j["reasons"] = e.reasons;
  j["degenerate"] = e.degenerate;
  j["holding"] = nlohmann::json::array();
  for (const auto& c : e.holding) j["holding"].push_back(case_json(c));
  j["boundary"] = nlohmann::json::array();
  for (const auto& c : e.boundary) j["boundary"].push_back(case_json(c));
  return j;
}

}  // namespace exactgrasp
