// verify --quality-column (docs/formats.md): reported quality values against the exact epsilon.
#include "exactgrasp/verify/quality_check.hpp"

#include <algorithm>
#include <numeric>

#include <nlohmann/json.hpp>

#include "exactgrasp/exact/reader.hpp"

namespace exactgrasp {

namespace {

// Inversions of v (pairs i < j with v[i] > v[j], strictly), counted by merge sort; v is sorted.
std::uint64_t count_inversions(std::vector<Q>& v, std::vector<Q>& tmp, std::size_t lo, std::size_t hi) {
  if (hi - lo < 2) return 0;
  const std::size_t mid = lo + (hi - lo) / 2;
  std::uint64_t n = count_inversions(v, tmp, lo, mid) + count_inversions(v, tmp, mid, hi);
  std::size_t i = lo, j = mid, k = lo;
  while (i < mid && j < hi) {
    if (v[j] < v[i]) {
      n += mid - i;  // v[j] is below every remaining left element
      tmp[k++] = v[j++];
    } else {
      tmp[k++] = v[i++];
    }
  }
  while (i < mid) tmp[k++] = v[i++];
  while (j < hi) tmp[k++] = v[j++];
  for (std::size_t x = lo; x < hi; ++x) v[x] = tmp[x];
  return n;
}

// Pairs with equal values among the sorted values (runs of `equal`).
template <class T, class Eq>
std::uint64_t tied_pairs(const std::vector<T>& sorted, Eq equal) {
  std::uint64_t n = 0, run = 1;
  for (std::size_t k = 1; k <= sorted.size(); ++k) {
    if (k < sorted.size() && equal(sorted[k - 1], sorted[k])) {
      ++run;
      continue;
    }
    n += run * (run - 1) / 2;
    run = 1;
  }
  return sorted.empty() ? 0 : n;
}

}  // namespace

bool quality_off(const ExactEps& eps, const Q& reported, const Q& tolerance) {
  return eps.compare(Q(reported - tolerance)) < 0 || eps.compare(Q(reported + tolerance)) > 0;
}

QualityCheck check_quality(const ContactSet& set, std::vector<ReportedQuality> listed, const QualityParams& params,
                           const Q& tolerance) {
  QualityCheck c;
  for (auto& l : listed) {
    QualityCheckRow row{std::move(l), Quality{}, false};
    row.exact = grasp_quality(set, row.listed.grasp, params);
    row.off = quality_off(row.exact.exact, row.listed.reported, tolerance);
    c.off += row.off;
    c.rows.push_back(std::move(row));
  }
  const std::size_t p = c.rows.size();
  c.pairs = p < 2 ? 0 : p * (p - 1) / 2;
  // Sorted by exact eps, then by the reported value: inside a group of equal eps the reported values
  // ascend, so the strict inversions of the reported sequence are exactly the discordant pairs.
  std::vector<std::size_t> order(p);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const int s = c.rows[a].exact.exact.compare(c.rows[b].exact.exact);
    return s != 0 ? s < 0 : c.rows[a].listed.reported < c.rows[b].listed.reported;
  });
  for (std::size_t k = 1; k < p; ++k)
    c.rows[order[k]].rank = c.rows[order[k - 1]].rank +
                            (c.rows[order[k - 1]].exact.exact.compare(c.rows[order[k]].exact.exact) != 0);
  std::vector<Q> reported(p), tmp(p);
  for (std::size_t k = 0; k < p; ++k) reported[k] = c.rows[order[k]].listed.reported;
  c.exact_ties = tied_pairs(order, [&](std::size_t a, std::size_t b) { return c.rows[a].exact.exact.compare(c.rows[b].exact.exact) == 0; });
  // reported ties with different eps: all reported ties minus those inside exact-tie groups
  std::vector<Q> by_reported = reported;
  std::sort(by_reported.begin(), by_reported.end());
  const std::uint64_t all_reported_ties = tied_pairs(by_reported, [](const Q& a, const Q& b) { return a == b; });
  std::uint64_t both = 0, run = 1;
  for (std::size_t k = 1; k <= p; ++k) {
    if (k < p && c.rows[order[k - 1]].exact.exact.compare(c.rows[order[k]].exact.exact) == 0 &&
        reported[k - 1] == reported[k]) {
      ++run;
      continue;
    }
    both += run * (run - 1) / 2;
    run = 1;
  }
  c.reported_ties = all_reported_ties - (p ? both : 0);
  c.inversions = count_inversions(reported, tmp, 0, p);
  return c;
}

std::string quality_check_text(const QualityCheck& c, const QualityParams& params, const Q& tolerance,
                               unsigned index_base) {
  std::string out = "quality " + std::string(metric_name(params.metric)) + " listed " + std::to_string(c.rows.size()) +
                    " off " + std::to_string(c.off) + " inversions " + std::to_string(c.inversions) + " of " +
                    std::to_string(c.pairs) + " pairs (exact ties " + std::to_string(c.exact_ties) +
                    ", reported ties " + std::to_string(c.reported_ties) + ")\n";
  for (const auto& r : c.rows) {
    if (!r.off) continue;
    std::string g;
    for (auto x : r.listed.grasp) g += (g.empty() ? "" : " ") + std::to_string(std::uint64_t{x} + index_base);
    out += "quality-off " + g + "  reported " + r.listed.reported.get_str() + "  exact " +
           quality_exact_text(r.exact, params) + "  line " + std::to_string(r.listed.line) + "\n";
  }
  out += "quality-tolerance |reported - eps| <= " + tolerance.get_str() + " (--tolerate-quality), parameters " +
         quality_parameters_text(params) + "\n";
  return out;
}

std::string quality_exact_text(const Quality& q, const QualityParams& params) {
  if (q.eps) return q.eps->get_str();
  return "in [" + fixed_decimal(q.lower, params.digits) + ", " + fixed_decimal(q.upper, params.digits) + "]";
}

std::string quality_check_json(const QualityCheck& c, const QualityParams& params, const Q& tolerance,
                               unsigned index_base, const std::string& column) {
  nlohmann::ordered_json head;
  head["column"] = valid_utf8(column);
  head["metric"] = metric_name(params.metric);
  head["center"] = {params.center.x.get_str(), params.center.y.get_str()};
  head["torque_scale"] = params.max_radius ? std::string("max-radius") : params.torque_scale.get_str();
  head["normalise"] = normalisation_name(params.normalisation);
  head["digits"] = params.digits;
  head["tolerance"] = tolerance.get_str();
  head["parameters"] = quality_parameters_text(params);
  head["listed"] = c.rows.size();
  head["off"] = c.off;
  head["pairs"] = c.pairs;
  head["inversions"] = c.inversions;
  head["kendall_distance"] = (c.pairs ? Q(Q(c.inversions) / Q(c.pairs)) : Q(0)).get_str();
  head["exact_ties"] = c.exact_ties;
  head["reported_ties"] = c.reported_ties;
  std::string out = head.dump();
  out.pop_back();  // the closing brace: the grasps follow, one a line
  out += ",\n  \"grasps\": [";
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    const QualityCheckRow& r = c.rows[k];
    nlohmann::ordered_json row;
    nlohmann::json g = nlohmann::json::array();
    for (auto x : r.listed.grasp) g.push_back(std::uint64_t{x} + index_base);
    row["grasp"] = g;
    row["line"] = r.listed.line;
    row["reported"] = r.listed.reported.get_str();
    row["exact"] = quality_exact_text(r.exact, params);
    row["fc"] = r.exact.fc;
    row["eps2"] = r.exact.rational ? nlohmann::json(r.exact.eps2.get_str()) : nlohmann::json(nullptr);
    row["eps"] = r.exact.eps ? nlohmann::json(r.exact.eps->get_str()) : nlohmann::json(nullptr);
    row["lower"] = fixed_decimal(r.exact.lower, params.digits);
    row["upper"] = fixed_decimal(r.exact.upper, params.digits);
    row["eps_decimal"] = to_decimal(Q((r.exact.lower + r.exact.upper) / 2));
    row["rank"] = r.rank;
    row["off"] = r.off;
    out += (k ? ",\n   " : "\n   ") + row.dump();
  }
  out += c.rows.empty() ? "]}" : "\n  ]}";
  return out;
}

}  // namespace exactgrasp
