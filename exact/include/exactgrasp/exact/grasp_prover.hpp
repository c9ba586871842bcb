// The certificate of one grasp, made once for every command (docs/formats.md "Certificates"):
// `exactgrasp certify` and its proofs, `certify` of the library (and so explain, verify's
// reports, the C++ API and Python) all print what GraspProver makes, so a grasp has one
// certificate whatever asks for it.
//
// Not FC: the first plane through two independent wrenches (in position order) with every
// wrench on one closed side. FC: a positive double solution proposes the coefficients of all
// wrenches but three (rounded to integers); one exact Cramer solve on the best-conditioned basis
// gives the other three, kept only if all are exactly > 0; otherwise the exact construction
// (certify_wrenches: −w_m as a nonnegative combination of a simplicial cone, summed over m).
// Doubles only propose: every certificate is exact, and the checkers re-check it.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <gmpxx.h>

#include "exactgrasp/exact/certificate.hpp"
#include "exactgrasp/exact/wrench_table.hpp"

namespace exactgrasp {

// One line of a proof, in numbers of the primitive integer wrenches ŵ (the coprime integer vector
// positively proportional to each boundary wrench).
struct ProofLine {
  enum Kind { fc, not_fc, cover };
  Kind kind = fc;
  // fc / not_fc: the grasp, as given; cover: the contacts of the cover, ascending (every grasp
  // of them is proved not FC by the same plane).
  std::vector<std::uint32_t> contacts;
  std::array<std::uint32_t, 3> basis{};  // fc: the lexicographically first independent positions
  std::vector<mpz_class> lambda;         // fc: λ̂ > 0, coprime, Σ λ̂_i ŵ_i = 0
  std::array<mpz_class, 3> normal;       // not_fc, cover: primitive v with v·ŵ ≥ 0 on every wrench listed
};

class GraspProver {
 public:
  // Over the wrenches of `table` (borrowed: it must outlive the prover).
  explicit GraspProver(const WrenchTable& table);

  // The certificate of one grasp (distinct contact indices, in the order given), on the
  // primitive integer wrenches ŵ of the table.
  void prove(std::span<const std::uint32_t> grasp, ProofLine& out);
  // The plane through ŵ_a and ŵ_b (sign −1: its opposite) as a primitive normal, into out.normal.
  void set_plane(std::uint32_t a, std::uint32_t b, int sign, ProofLine& out) const;
  // An fc or not_fc line as a Certificate on the wrenches as read (λ_i = λ̂_i / to_raw(i),
  // normalised; the normal as it is).
  Certificate certificate(const ProofLine& l) const;
  // w_i = ŵ_i · to_raw(i).
  const Q& to_raw(std::size_t i) const { return to_raw_[i]; }

  std::uint64_t slow = 0;  // grasps that needed the exact construction

 private:
  bool solve_fc(const std::uint32_t* w, std::size_t m, ProofLine& out) const;
  void prove_slow(std::span<const std::uint32_t> grasp, ProofLine& out);

  const WrenchTable& table_;
  std::vector<Q> to_raw_;                     // w_i = ŵ_i · to_raw_[i]: λ_i = λ̂_i / to_raw_[i]
  std::vector<std::array<double, 3>> unit_;  // ŵ_i / |ŵ_i| in doubles: chooses, never decides
  std::vector<double> length_;               // |ŵ_i| in doubles
};

}  // namespace exactgrasp
