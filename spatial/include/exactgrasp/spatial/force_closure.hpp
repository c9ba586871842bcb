// Dimension-generic exact force closure (docs/spatial.md "The test"): a finite set of wrenches of
// Q^D is force closure iff it positively spans R^D, iff it has rank D and some λ > 0 (every entry)
// has Σ λ_k w_k = 0. Decided exactly, with a certificate either way, on the primitive integer
// wrenches ŵ_k (the coprime integer vector positively proportional to w_k, as in the planar proofs):
//   FC:     λ_k > 0 coprime integers with Σ λ_k ŵ_k = 0, and D positions whose ŵ have det ≠ 0;
//   not FC: a primitive v ≠ 0 with v·ŵ_k ≥ 0 for every k.
// Doubles only propose (a small phase-1 simplex in doubles picks a basis or the wrenches a
// separating plane touches); one exact fraction-free solve and exact checks decide; when the
// proposal does not verify, an exact phase-1 simplex over mpq_class with Bland's rule decides.
// Every returned decision has been checked exactly (check_decision) before it is returned.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "exactgrasp/spatial/vec.hpp"

namespace exactgrasp::spatial {

template <int D>
struct Decision {
  bool fc = false;
  std::array<std::uint32_t, D> basis{};  // fc: the lexicographically first D independent positions
  std::vector<mpz_class> lambda;         // fc: one coprime integer λ_k > 0 per wrench, Σ λ_k ŵ_k = 0
  ZVector<D> normal{};                   // not fc: primitive v ≠ 0 with v·ŵ_k ≥ 0 for every k
  bool by_filter = false;                // decided by verifying the double proposal (no exact LP)
};

// How decide() works: `filtered` (the double proposal, verified exactly; the exact LP when it does
// not verify) or `exact_lp` (the exact LP alone: the reference the filter is tested against).
enum class Method { filtered, exact_lp };

// The primitive integer vector positively proportional to w ≠ 0 (w = 0 stays 0).
template <int D>
ZVector<D> primitive(const QVector<D>& w);

// The wrenches as the double proposal reads them: ŵ_k scaled by a power of two so that its largest
// component lies in [1/2, 1) (exact scalings; `scale[k]` is the exponent taken off, for the exact
// solve). Precomputed once per contact by the enumeration.
template <int D>
struct Scaled {
  std::array<double, D> w{};
  long exponent = 0;
  bool finite = true;  // false if a component does not fit a double: no proposal then
};
template <int D>
Scaled<D> scaled(const ZVector<D>& w);

// Force closure of the wrenches ŵ (nonzero), decided exactly with its certificate. `hint` (the
// scaled ŵ, same order) may be given to save the conversions; empty: computed here.
template <int D>
Decision<D> decide(std::span<const ZVector<D>> w, Method method = Method::filtered,
                   std::span<const Scaled<D>> hint = {});

// Whether `d` proves what it says about ŵ (the rules above); nullopt if it holds, else why not.
template <int D>
std::optional<std::string> check_decision(const Decision<D>& d, std::span<const ZVector<D>> w);

// The independent brute check, by the definition: rank D, and no (D−1)-subset of the wrenches
// whose orthogonal complement is a line spanned by a v with v·w_k ≥ 0 for all k (or ≤ 0 for all k)
// (when the wrenches span R^D, such a v exists iff they do not positively span). Plain mpq_class
// Gaussian elimination, sharing no code with decide(); C(N, D−1) eliminations: small sets only.
template <int D>
bool brute_positively_spans(std::span<const QVector<D>> w);

// Whether the cone spanned by the vectors is pointed: some d has d·e > 0 for every e (no nonnegative
// combination of them, not all zero, is 0). Exact LP. Used by the reader for explicit edges.
bool cone_is_pointed(std::span<const Vec3> edges);

}  // namespace exactgrasp::spatial
