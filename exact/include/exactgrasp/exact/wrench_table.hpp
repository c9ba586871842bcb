// The boundary wrenches of a contact set, prepared for fast exact sign tests.
//
// Every sign the oracle needs is the sign of a triple product det[u, v, w] of three boundary
// wrenches. WrenchTable answers it with a static floating-point filter (error bound proved in
// docs/filter.md) and falls back to exact integer arithmetic when the filter cannot decide.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <gmpxx.h>

#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp {

// How often the filter decided and how often the exact path ran.
struct FilterStats {
  std::uint64_t filtered = 0;
  std::uint64_t exact = 0;
};

class WrenchTable {
 public:
  explicit WrenchTable(const ContactSet& set);
  explicit WrenchTable(std::vector<Wrench> wrenches);

  std::size_t size() const { return exact_.size(); }
  std::size_t contacts() const { return exact_.size() / 2; }
  // The exact wrench, as read (not scaled).
  const Wrench& wrench(std::size_t a) const { return exact_[a]; }

  // sign det[w_a, w_b, w_c]: +1, 0 or −1, always exact.
  int orient(std::size_t a, std::size_t b, std::size_t c) const;
  // Whether w_a × w_b = 0 (the two wrenches are parallel), exact.
  bool parallel(std::size_t a, std::size_t b) const;

  // The filter's view of one pair: approximate cross product and its error scale.
  struct PairApprox {
    double c[3];   // fl(ũ × ṽ)
    double C[3];   // fl(|ũ| ×₊ |ṽ|): the cross product of absolute values with + in place of −
    bool ok;       // both wrenches filterable
  };
  PairApprox pair(std::size_t a, std::size_t b) const;
  // sign of det[w_a, w_b, w_c] given the precomputed pair (a, b); exact fallback if needed.
  int orient(const PairApprox& ab, std::size_t a, std::size_t b, std::size_t c) const;

  mutable FilterStats stats;

 private:
  struct Approx {
    double v[3];
    double abs[3];
    bool ok;
  };
  int orient_exact(std::size_t a, std::size_t b, std::size_t c) const;
  void prepare();

  std::vector<Wrench> exact_;
  std::vector<std::array<mpz_class, 3>> scaled_;  // primitive integer multiple of each wrench
  std::vector<Approx> approx_;
};

}  // namespace exactgrasp
