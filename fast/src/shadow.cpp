#include "exactgrasp/fast/shadow.hpp"

#include <algorithm>

#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/fast/double_range.hpp"

namespace exactgrasp::fast {
namespace {

std::string wrench_name(std::size_t w) { return "w_" + std::to_string(w / 2) + (w % 2 ? "r" : "l"); }

std::string question_text(const ShadowDisagreement& d) {
  const auto& w = d.wrenches;
  if (d.question == std::string("parallel"))
    return wrench_name(w[0]) + " parallel to " + wrench_name(w[1]);
  if (d.question == std::string("dot sign")) return "sign " + wrench_name(w[0]) + " · " + wrench_name(w[1]);
  if (d.question == std::string("coefficient sign"))
    return "sign of the " + wrench_name(w[2]) + " coefficient of " + wrench_name(w[0]) + " in the basis " +
           wrench_name(w[1]) + ", " + wrench_name(w[2]);
  return "sign det[" + wrench_name(w[0]) + ", " + wrench_name(w[1]) + ", " + wrench_name(w[2]) + "]";
}

// "A.2 row 5"; the one-row conditions by name alone.
std::string condition_row_name(std::size_t c, unsigned row) {
  std::string s = kConditionNames[c];
  if (kConditionRows[c] > 1) s += " row " + std::to_string(row);
  return s;
}
// The distinct contacts of an evaluation, "4 7".
std::string contacts_text(const std::array<std::uint32_t, 3>& c) {
  std::string s = std::to_string(c[0]);
  if (c[1] != c[0]) s += " " + std::to_string(c[1]);
  if (c[2] != c[0] && c[2] != c[1]) s += " " + std::to_string(c[2]);
  return s;
}

void diff(const std::vector<std::vector<std::uint32_t>>& fast, const std::vector<std::vector<std::uint32_t>>& exact,
          ShadowReport& r) {
  std::size_t a = 0, b = 0;
  while (a < fast.size() || b < exact.size()) {
    if (b == exact.size() || (a < fast.size() && fast[a] < exact[b])) r.extra.push_back(fast[a++]);
    else if (a == fast.size() || exact[b] < fast[a]) r.missing.push_back(exact[b++]);
    else ++a, ++b, ++r.agree;
  }
}

}  // namespace

ShadowReport run_shadow(const ContactSet& set, double tolerance, bool pairs, CaseBMode case_b) {
  require_double_range(set);  // the double kernel decides the engine's path
  ShadowReport r;
  r.arity = pairs ? 2 : 3;
  const DoubleSigns f(set, tolerance);
  const WrenchTable e(set);
  const ShadowKernel shadow(f, e);
  Engine<ShadowKernel> engine(shadow, case_b);
  std::vector<std::vector<std::uint32_t>> exact;
  if (pairs) {
    for (const auto& [j, k] : engine.fc_pairs()) r.fast_grasps.push_back({j, k});
    for (const auto& [j, k] : exact_fc_pairs(e)) exact.push_back({j, k});
  } else {
    engine.fc_triples([&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { r.fast_grasps.push_back({i, j, k}); });
    exact_fc_triples(e, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { exact.push_back({i, j, k}); });
  }
  r.counts = shadow.counts();
  r.kept = shadow.kept();
  r.rows = shadow.row_counts();
  r.kept_conditions = shadow.kept_conditions();
  r.disagreements = shadow.total_disagreements();
  diff(r.fast_grasps, exact, r);
  return r;
}

std::string disagreement_text(const ShadowDisagreement& d) {
  return "[" + std::string(kDecisionNames[static_cast<unsigned>(d.decision)]) + "] " + question_text(d) + ": fast " +
         std::to_string(d.fast_answer) + " / exact " + std::to_string(d.exact_answer);
}
std::string condition_disagreement_text(const ShadowKernel::ConditionDisagreement& d) {
  return condition_row_name(static_cast<std::size_t>(d.condition), d.row) + ", anchor " + std::to_string(d.anchor) +
         ", contacts " + contacts_text(d.contacts) + ": " + question_text(d.sign) + ": fast " +
         std::to_string(d.sign.fast_answer) + " / exact " + std::to_string(d.sign.exact_answer);
}

std::string shadow_text(const ShadowReport& r, std::size_t max_listed) {
  std::string s = "shadow: decisions " + std::to_string([&] {
    std::uint64_t t = 0;
    for (const auto& c : r.counts) t += c.decisions;
    return t;
  }()) + " disagreements " + std::to_string(r.disagreements) + "\n";
  for (std::size_t d = 0; d < r.counts.size(); ++d) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-58s decisions %12llu  disagree %8llu\n", kDecisionNames[d],
                  static_cast<unsigned long long>(r.counts[d].decisions),
                  static_cast<unsigned long long>(r.counts[d].disagreements));
    s += line;
  }
  s += "conditions (one line per condition and row: evaluations, evaluations with a sign that disagreed):\n";
  for (std::size_t c = 0; c < r.rows.size(); ++c)
    for (unsigned row = 1; row <= kConditionRows[c]; ++row) {
      char line[160];
      std::snprintf(line, sizeof line, "  %-34s evaluations %12llu  disagree %8llu\n", condition_row_name(c, row).c_str(),
                    static_cast<unsigned long long>(r.rows[c][row].evaluations),
                    static_cast<unsigned long long>(r.rows[c][row].disagreements));
      s += line;
    }
  if (!r.kept_conditions.empty()) s += "first condition disagreements (fast answer / exact answer):\n";
  for (const auto& d : r.kept_conditions) s += "  " + condition_disagreement_text(d) + "\n";
  if (!r.kept.empty()) s += "first disagreements (fast answer / exact answer):\n";
  for (const auto& d : r.kept)
    s += "  [" + std::string(kDecisionNames[static_cast<unsigned>(d.decision)]) + "] " + question_text(d) + ": " +
         std::to_string(d.fast_answer) + " / " + std::to_string(d.exact_answer) + "\n";
  s += "grasps: missing " + std::to_string(r.missing.size()) + " extra " + std::to_string(r.extra.size()) +
       " agree " + std::to_string(r.agree) + " (fast against exact)\n";
  auto list = [&](const char* kind, const std::vector<std::vector<std::uint32_t>>& g) {
    for (std::size_t k = 0; k < g.size() && k < max_listed; ++k) {
      s += kind;
      for (auto c : g[k]) s += " " + std::to_string(c);
      s += "\n";
    }
    if (g.size() > max_listed) s += "  ... (" + std::to_string(g.size() - max_listed) + " more)\n";
  };
  list("missing", r.missing);
  list("extra", r.extra);
  return s;
}

nlohmann::json shadow_json(const ShadowReport& r) {
  nlohmann::json j;
  j["disagreements"] = r.disagreements;
  nlohmann::json per = nlohmann::json::array();
  for (std::size_t d = 0; d < r.counts.size(); ++d)
    per.push_back({{"decision", kDecisionNames[d]}, {"decisions", r.counts[d].decisions},
                   {"disagreements", r.counts[d].disagreements}});
  j["per_decision"] = per;
  nlohmann::json kept = nlohmann::json::array();
  for (const auto& d : r.kept)
    kept.push_back({{"decision", kDecisionNames[static_cast<unsigned>(d.decision)]},
                    {"question", question_text(d)},
                    {"wrenches", d.wrenches},
                    {"contacts", {d.wrenches[0] / 2, d.wrenches[1] / 2, d.wrenches[2] / 2}},
                    {"fast", d.fast_answer},
                    {"exact", d.exact_answer}});
  j["first_disagreements"] = kept;
  nlohmann::json cond = nlohmann::json::array();
  for (std::size_t c = 0; c < r.rows.size(); ++c)
    for (unsigned row = 1; row <= kConditionRows[c]; ++row)
      cond.push_back({{"condition", kConditionNames[c]}, {"row", row}, {"evaluations", r.rows[c][row].evaluations},
                      {"disagreements", r.rows[c][row].disagreements}});
  j["per_condition"] = cond;
  nlohmann::json kc = nlohmann::json::array();
  for (const auto& d : r.kept_conditions)
    kc.push_back({{"condition", kConditionNames[static_cast<std::size_t>(d.condition)]},
                  {"row", d.row},
                  {"anchor", d.anchor},
                  {"contacts", d.contacts},
                  {"question", question_text(d.sign)},
                  {"fast", d.sign.fast_answer},
                  {"exact", d.sign.exact_answer}});
  j["first_condition_disagreements"] = kc;
  j["missing"] = r.missing;
  j["extra"] = r.extra;
  j["agree"] = r.agree;
  return j;
}

}  // namespace exactgrasp::fast
