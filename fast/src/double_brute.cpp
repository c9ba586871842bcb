#include "exactgrasp/fast/double_brute.hpp"

#include "exactgrasp/engine/brute_force.hpp"

namespace exactgrasp::fast {

DoubleSigns::DoubleSigns(const ContactSet& set, double tolerance) : tol_(tolerance) {
  for (const auto& w : boundary_wrenches(set)) {
    w_.emplace_back(w.x.get_d(), w.y.get_d(), w.t.get_d());
    abs_.push_back(w_.back().cwiseAbs());
  }
}

std::vector<std::array<std::uint32_t, 3>> double_fc_triples(const ContactSet& set, double tolerance) {
  std::vector<std::array<std::uint32_t, 3>> out;
  brute_fc_triples(DoubleSigns(set, tolerance),
                   [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { out.push_back({i, j, k}); });
  return out;
}

std::vector<std::array<std::uint32_t, 2>> double_fc_pairs(const ContactSet& set, double tolerance) {
  return brute_fc_pairs(DoubleSigns(set, tolerance));
}

}  // namespace exactgrasp::fast
