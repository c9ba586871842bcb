#include "exactgrasp/verify/verify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>
#include <type_traits>
#include <stdexcept>

#include "exactgrasp/exact/explain.hpp"
#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/wrench_table.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>

namespace exactgrasp {

// =============================================================================================
// TruthSet
// =============================================================================================
namespace {

constexpr std::uint64_t kBits = 21;
constexpr std::uint64_t kMask = (std::uint64_t{1} << kBits) - 1;
// Always a bitset up to this many grasps (1 MiB); beyond, sparse until the sorted array would
// outgrow the bitset (and the bitset stays within 2^35 bits = 4 GiB).
constexpr std::uint64_t kDenseAlways = std::uint64_t{1} << 23;
constexpr std::uint64_t kDenseMax = std::uint64_t{1} << 35;

std::uint64_t choose2(std::uint64_t n) { return n < 2 ? 0 : n * (n - 1) / 2; }
std::uint64_t choose3(std::uint64_t n) {
  if (n < 3) return 0;
  // n(n-1)(n-2) is divisible by 6; n < 2^21 keeps the product below 2^63.
  return n * (n - 1) * (n - 2) / 6;
}

}  // namespace

TruthSet::TruthSet(std::size_t contacts, std::size_t arity) : n_(contacts), arity_(arity) {
  if (arity != 2 && arity != 3) throw std::invalid_argument("TruthSet: arity must be 2 or 3");
  if (contacts >= (std::size_t{1} << kBits))
    throw std::length_error("contact sets of 2^21 (2097152) contacts or more are not supported");
  const std::uint64_t n = contacts;
  universe_ = arity == 2 ? choose2(n) : choose3(n);
  pbase_.resize(n + 1);
  base1_.resize(n + 1);
  for (std::uint64_t j = 0; j <= n; ++j) pbase_[j] = j == 0 ? 0 : pbase_[j - 1] + (n - j);
  for (std::uint64_t i = 0; i <= n; ++i) {
    const std::uint64_t rest = i == 0 ? 0 : (n >= i ? n - i : 0);  // n-1-(i-1)
    base1_[i] = i == 0 ? 0 : base1_[i - 1] + (rest >= 2 ? rest * (rest - 1) / 2 : 0);
  }
  if (universe_ <= kDenseAlways) {
    dense_ = true;
    bits_.assign((universe_ + 63) / 64, 0);
  }
}

std::uint64_t TruthSet::rank(const std::uint32_t* g) const {
  if (arity_ == 2) return pbase_[g[0]] + (g[1] - g[0] - 1);
  return base1_[g[0]] + (pbase_[g[1]] - pbase_[g[0] + 1]) + (g[2] - g[1] - 1);
}

void TruthSet::unrank(std::uint64_t r, std::uint32_t* out) const {
  if (arity_ == 2) {
    const auto i = static_cast<std::size_t>(std::upper_bound(pbase_.begin(), pbase_.end(), r) - pbase_.begin() - 1);
    out[0] = static_cast<std::uint32_t>(i);
    out[1] = static_cast<std::uint32_t>(r - pbase_[i] + i + 1);
    return;
  }
  const auto i = static_cast<std::size_t>(std::upper_bound(base1_.begin(), base1_.end(), r) - base1_.begin() - 1);
  const std::uint64_t rem = r - base1_[i] + pbase_[i + 1];
  const auto j = static_cast<std::size_t>(std::upper_bound(pbase_.begin(), pbase_.end(), rem) - pbase_.begin() - 1);
  out[0] = static_cast<std::uint32_t>(i);
  out[1] = static_cast<std::uint32_t>(j);
  out[2] = static_cast<std::uint32_t>(rem - pbase_[j] + j + 1);
}

std::uint64_t TruthSet::key(const std::uint32_t* g) const {
  std::uint64_t k = 0;
  for (std::size_t a = 0; a < arity_; ++a) k = (k << kBits) | g[a];
  return k;
}

void TruthSet::unkey(std::uint64_t k, std::uint32_t* out) const {
  for (std::size_t a = arity_; a-- > 0;) {
    out[a] = static_cast<std::uint32_t>(k & kMask);
    k >>= kBits;
  }
}

void TruthSet::go_dense() {
  dense_ = true;
  bits_.assign((universe_ + 63) / 64, 0);
  std::uint32_t g[3];
  for (std::uint64_t k : keys_) {
    unkey(k, g);
    const std::uint64_t r = rank(g);
    bits_[r / 64] |= std::uint64_t{1} << (r % 64);
  }
  std::vector<std::uint64_t>().swap(keys_);
}

void TruthSet::push(const std::uint32_t* g) {
  ++size_;
  if (dense_) {
    const std::uint64_t r = rank(g);
    bits_[r / 64] |= std::uint64_t{1} << (r % 64);
    return;
  }
  keys_.push_back(key(g));
  if (universe_ <= kDenseMax && keys_.size() * 64 > universe_) go_dense();
}

void TruthSet::finish() {
  if (dense_) return;
  keys_.shrink_to_fit();
  offsets_.assign(n_ + 1, 0);
  std::size_t s = 0;
  for (std::size_t i = 0; i <= n_; ++i) {
    while (s < keys_.size() && (keys_[s] >> (kBits * (arity_ - 1))) < i) ++s;
    offsets_[i] = s;
  }
}

std::uint64_t TruthSet::find(const std::uint32_t* g) const {
  if (dense_) {
    const std::uint64_t r = rank(g);
    return (bits_[r / 64] >> (r % 64) & 1) ? r : npos;
  }
  const std::uint64_t k = key(g);
  const auto b = keys_.begin() + static_cast<std::ptrdiff_t>(offsets_[g[0]]);
  const auto e = g[0] + 1 <= n_ ? keys_.begin() + static_cast<std::ptrdiff_t>(offsets_[g[0] + 1]) : keys_.end();
  const auto it = std::lower_bound(b, e, k);
  return it != e && *it == k ? static_cast<std::uint64_t>(it - keys_.begin()) : npos;
}

void TruthSet::grasp_at(std::uint64_t slot, std::uint32_t* out) const {
  if (dense_)
    unrank(slot, out);
  else
    unkey(keys_[slot], out);
}

TruthSet compute_truth(const ContactSet& set, std::size_t arity) {
  TruthSet t(set.size(), arity);
  const WrenchTable table(set);
  // The exact output-sensitive engine (equal to the brute-force oracle: tests/test_engine.cpp).
  if (arity == 2) {
    for (const auto& [j, k] : exact_fc_pairs(table)) {
      const std::uint32_t g[2] = {j, k};
      t.push(g);
    }
  } else {
    exact_fc_triples(table, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
      const std::uint32_t g[3] = {i, j, k};
      t.push(g);
    });
  }
  t.finish();
  return t;
}

// =============================================================================================
// Explanations
// =============================================================================================
namespace {

std::string vec_text(const Wrench& v) {
  return "(" + v.x.get_str() + ", " + v.y.get_str() + ", " + v.t.get_str() + ")";
}
std::string point_text(const Q& x, const Q& y) { return "(" + x.get_str() + ", " + y.get_str() + ")"; }

Q abs_q(const Q& q) { return sgn(q) < 0 ? Q(-q) : q; }

// ------------------------------------------------------------------------------------------
// HOOK(explain.hpp): the one place where the thesis algorithm's per-anchor case conditions
// (exact/explain.hpp) attach their short reasons to a difference: which case condition sits
// exactly on its boundary for this triple, or holds only through an exact equality.
// ------------------------------------------------------------------------------------------
std::vector<std::string> thesis_conditions(const ContactSet& set, const Grasp& grasp) {
  if (grasp.size() != 3) return {};
  std::vector<std::string> notes = boundary_notes(set, grasp[0], grasp[1], grasp[2]);
  constexpr std::size_t kShown = 4;
  if (notes.size() > kShown) {
    const std::size_t more = notes.size() - kShown;
    notes.resize(kShown);
    notes.push_back("... (" + std::to_string(more) + " more: exactgrasp explain)");
  }
  return notes;
}

}  // namespace

std::string wrench_name(const Grasp& grasp, std::size_t position, unsigned index_base) {
  return "w_" + std::to_string(std::uint64_t{grasp[position / 2]} + index_base) + (position % 2 ? "r" : "l");
}

std::string shift_contact_numbers(const std::string& text, unsigned index_base) {
  if (index_base == 0) return text;
  // A number is a contact number when it follows "w_", "anchor ", "contact " or "contacts ", or
  // continues such a list (", 4", " and 4"); numbers inside rationals ("1/2", "0.5") never are.
  std::string out;
  out.reserve(text.size() + 8);
  bool in_list = false;
  const auto ends_with = [&](std::string_view w) {
    return out.size() >= w.size() && std::string_view(out).substr(out.size() - w.size()) == w;
  };
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (!digit(c)) {
      if (c != ',' && c != ' ' && c != 'a' && c != 'n' && c != 'd') in_list = false;
      out += c;
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && digit(text[j])) ++j;
    const bool after_word = ends_with("w_") || ends_with("anchor ") || ends_with("contact ") || ends_with("contacts ");
    const bool listed = in_list && (ends_with(", ") || ends_with(" and "));
    const bool whole = (j == text.size() || (text[j] != '/' && text[j] != '.')) && j - i < 10;
    if ((after_word || listed) && whole) {
      out += std::to_string(std::stoull(text.substr(i, j - i)) + index_base);
      in_list = true;
    } else {
      out.append(text, i, j - i);
      in_list = false;
    }
    i = j;
  }
  return out;
}

namespace {

// One vertex candidate of the margin LP on face {v_c = sigma}: a corner (x = e1, y = e2), two g's
// equal on the edge x = e (or y = e), or three g's equal.
struct Candidate {
  int c = 0, sigma = 1, kind = 0;  // kind 0 corner, 1 edge x = e, 2 edge y = e, 3 triple
  int e1 = 0, e2 = 0;
  std::size_t k = 0, l = 0, q = 0;
};

// The margin LP is solved twice over one enumeration (for_each_candidate, written once over the
// number type): first in interval arithmetic (IA, CGAL::Interval_nt with directed rounding), which
// bounds every candidate's value and drops the candidates that cannot be the minimum, then exactly
// (Q) for the survivors only. With 100,000-digit input the exact pass is what costs (every rational
// operation is a 100,000-digit multiplication and gcd): the filter keeps it to the candidates whose
// value the doubles cannot separate from the minimum (usually a handful of ~500).
using IA = CGAL::Interval_nt<false>;

// Whether a divisor is exactly zero (the system has no solution), certainly nonzero, or unknown.
enum class Zero { yes, no, unknown };
inline Zero zero_test(const Q& d) { return sgn(d) == 0 ? Zero::yes : Zero::no; }
inline Zero zero_test(const IA& d) {
  if (d.inf() > 0 || d.sup() < 0) return Zero::no;
  return d.inf() == 0 && d.sup() == 0 ? Zero::yes : Zero::unknown;
}
// Whether x lies in [-1, 1]: yes, no, or unknown (an interval across ±1, or not finite).
enum class In { yes, no, unknown };
inline In in_unit(const Q& x) { return x > 1 || x < -1 ? In::no : In::yes; }
inline In in_unit(const IA& x) {
  if (x.inf() > 1 || x.sup() < -1) return In::no;  // false for NaN bounds: then unknown
  return x.inf() >= -1 && x.sup() <= 1 ? In::yes : In::unknown;
}
inline bool finite(const IA& v) { return std::isfinite(v.inf()) && std::isfinite(v.sup()); }

// Calls, in one fixed order (the same for every number type), for every candidate `idx` with
// want(idx): f(idx, cand, x, y, h(x, y), in) if its system has a solution (x, y) that may lie in
// the square (`in`: In::yes when it certainly does), or unknown(idx) when the number type cannot
// tell whether the system is solvable or its solution is bounded (intervals only). Candidates not
// wanted cost nothing: the pair differences are computed on first use. same(k, l, j): whether
// u[k][j] == u[l][j] exactly (an equality test, no arithmetic), which decides the structural
// zeros of the systems' determinants (equal components) for both number types. Returns the
// number of candidates.
template <class T, class S, class W, class F, class U>
std::size_t for_each_candidate(const std::vector<std::array<T, 3>>& u, S&& same, W&& want, F&& f, U&& unknown) {
  const std::size_t m = u.size();
  std::vector<T> al(m), be(m), ga(m);
  std::size_t idx = 0;
  for (int c = 0; c < 3; ++c)
    for (int sigma : {1, -1}) {
      const int a = (c + 1) % 3, b = (c + 2) % 3;
      for (std::size_t k = 0; k < m; ++k) {
        al[k] = sigma > 0 ? T(-u[k][c]) : u[k][c];
        be[k] = -u[k][a];
        ga[k] = -u[k][b];
      }
      // (be_k - be_l, ga_k - ga_l, al_l - al_k), on first use.
      std::vector<std::optional<std::array<T, 3>>> diff(m * m);
      const auto d = [&](std::size_t k, std::size_t l) -> const std::array<T, 3>& {
        auto& x = diff[k * m + l];
        if (!x) x = std::array<T, 3>{be[k] - be[l], ga[k] - ga[l], al[l] - al[k]};
        return *x;
      };
      const auto h = [&](const T& x, const T& y) {
        T mx = al[0] + be[0] * x + ga[0] * y;
        for (std::size_t k = 1; k < m; ++k) {
          T v = al[k] + be[k] * x + ga[k] * y;
          if constexpr (std::is_same_v<T, IA>)
            mx = CGAL::max(mx, v);
          else if (v > mx)
            mx = v;
        }
        return mx;
      };
      Candidate cand;
      cand.c = c;
      cand.sigma = sigma;
      // One candidate: x = xn / den, y = yn / den (den = 1: the corners); zero: den is 0 exactly.
      const auto emit = [&](std::size_t id, bool zero, const auto& den_of, const auto& xn, const auto& yn) {
        if (zero) return;
        const T den = den_of();
        const Zero z = zero_test(den);
        if (z == Zero::yes) return;
        if (z == Zero::unknown) return unknown(id);
        const T xt = xn(), yt = yn();
        if constexpr (std::is_same_v<T, Q>)  // |x| <= 1 iff |xt| <= |den|: a comparison, no division
          if (cmp(abs_q(xt), abs_q(den)) > 0 || cmp(abs_q(yt), abs_q(den)) > 0) return;
        const T x = xt / den, y = yt / den;
        const In ix = in_unit(x), iy = in_unit(y);
        if (ix == In::no || iy == In::no) return;
        if constexpr (std::is_same_v<T, IA>)
          if (!finite(x) || !finite(y)) return unknown(id);
        f(id, cand, x, y, h(x, y), ix == In::yes && iy == In::yes ? In::yes : In::unknown);
      };
      const T one(1);
      cand.kind = 0;
      for (int x : {-1, 1})
        for (int y : {-1, 1}) {
          cand.e1 = x, cand.e2 = y;
          if (want(idx))
            emit(idx, false, [&]() -> T { return one; }, [&]() -> T { return T(x); }, [&]() -> T { return T(y); });
          ++idx;
        }
      for (std::size_t k = 0; k < m; ++k)
        for (std::size_t l = k + 1; l < m; ++l) {
          cand.k = k, cand.l = l;
          for (int e : {-1, 1}) {
            cand.e1 = e;
            cand.kind = 1;  // x = e
            if (want(idx)) {
              // References, not a structured binding: clang 14 cannot capture one in a lambda.
              const auto& p = d(k, l);
              const T &db = p[0], &dg = p[1], &da = p[2];
              // x = e = (e dg) / dg, y = (da - db e) / dg.
              emit(idx, same(k, l, b), [&]() -> T { return dg; }, [&]() -> T { return dg * T(e); },
                   [&]() -> T { return da - db * T(e); });
            }
            ++idx;
            cand.kind = 2;  // y = e
            if (want(idx)) {
              const auto& p = d(k, l);
              const T &db = p[0], &dg = p[1], &da = p[2];
              // x = (da - dg e) / db, y = e = (e db) / db.
              emit(idx, same(k, l, a), [&]() -> T { return db; }, [&]() -> T { return da - dg * T(e); },
                   [&]() -> T { return db * T(e); });
            }
            ++idx;
          }
          cand.kind = 3;
          for (std::size_t q = l + 1; q < m; ++q) {
            cand.q = q;
            if (want(idx)) {
              const auto& p = d(k, l);
              const T &db = p[0], &dg = p[1], &da = p[2];
              const auto& p2 = d(k, q);
              const T &db2 = p2[0], &dg2 = p2[1], &da2 = p2[2];
              // db dg2 - dg db2 is 0 when a factor of each product is.
              const bool zero = (same(k, l, a) || same(k, q, b)) && (same(k, l, b) || same(k, q, a));
              emit(
                  idx, zero, [&]() -> T { return db * dg2 - dg * db2; }, [&]() -> T { return da * dg2 - dg * da2; },
                  [&]() -> T { return db * da2 - da * db2; });
            }
            ++idx;
          }
        }
    }
  return idx;
}
// u_k = w_k / |w_k|_1, exactly.
std::vector<std::array<Q, 3>> normalised(const std::vector<Wrench>& w) {
  std::vector<std::array<Q, 3>> u(w.size());
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Q norm = abs_q(w[k].x) + abs_q(w[k].y) + abs_q(w[k].t);
    u[k] = {w[k].x / norm, w[k].y / norm, w[k].t / norm};
  }
  return u;
}

Q margin_of(const std::vector<Wrench>& w, Wrench* direction, MarginStats* stats = nullptr, bool exhaustive = false) {
  // Normalised wrenches u_k = w_k / |w_k|_1. d = min over the 6 faces {v_c = ±1} of the cube of
  // min over (v_a, v_b) in [-1,1]^2 of h(v) = max_k g_k(v), g_k(v) = -v.u_k. h is convex and
  // piecewise linear: its minimum over the square is attained at a vertex of the LP
  // min s s.t. s >= g_k(v), |v_a|, |v_b| <= 1 — three independent tight constraints: three g's
  // equal, two g's equal on an edge of the square, or a corner.
  // The answer (the minimum, and the first candidate in enumeration order attaining it) is
  // decided exactly: the interval pass only drops candidates whose value is certainly above the
  // value of a candidate certainly in the square (so above the minimum), and the exact pass
  // evaluates every other one in the same order, as if it were alone.
  const std::vector<std::array<Q, 3>> u = normalised(w);
  const auto same = [&](std::size_t k, std::size_t l, int j) {
    return u[k][static_cast<std::size_t>(j)] == u[l][static_cast<std::size_t>(j)];
  };
  std::vector<std::array<IA, 3>> ui(u.size());
  for (std::size_t k = 0; k < u.size(); ++k)
    for (std::size_t j = 0; j < 3; ++j) {
      const auto p = CGAL::to_interval(u[k][j]);
      ui[k][j] = IA(p.first, p.second);
    }
  // Interval pass: lower[idx] bounds candidate idx's value from below (-inf: unknown; absent: it
  // certainly has no solution in the square); upper = the least upper bound of a candidate
  // certainly in the square (the corners always are).
  std::vector<double> lower(64 * u.size() * u.size(), std::numeric_limits<double>::infinity());
  double upper = std::numeric_limits<double>::infinity();
  std::size_t candidates = 0;
  {
    CGAL::Protect_FPU_rounding<true> guard;
    const auto slot = [&](std::size_t idx) -> double& {
      if (idx >= lower.size()) lower.resize(idx + 1, std::numeric_limits<double>::infinity());
      return lower[idx];
    };
    candidates = for_each_candidate(
        ui, same, [](std::size_t) { return true; },
        [&](std::size_t idx, const Candidate&, const IA&, const IA&, const IA& v, In in) {
          if (!finite(v)) {
            slot(idx) = -std::numeric_limits<double>::infinity();
            return;
          }
          slot(idx) = v.inf();
          if (in == In::yes) upper = std::min(upper, v.sup());
        },
        [&](std::size_t idx) { slot(idx) = -std::numeric_limits<double>::infinity(); });
  }
  // Exact pass over the survivors: lower <= upper (NaN never survives a comparison, so test the
  // negation).
  const auto want = [&](std::size_t idx) { return exhaustive || (idx < lower.size() && !(lower[idx] > upper)); };
  bool have = false;
  Q best;
  Wrench best_v;
  for_each_candidate(
      u, same, want,
      [&](std::size_t, const Candidate& c, const Q& x, const Q& y, const Q& v, In) {
        if (have && !(v < best)) return;
        best = v;
        Q comp[3];
        comp[c.c] = c.sigma;
        comp[(c.c + 1) % 3] = x;
        comp[(c.c + 2) % 3] = y;
        best_v = Wrench{comp[0], comp[1], comp[2]};
        have = true;
      },
      [](std::size_t) {});
  if (stats) {
    stats->candidates = candidates;
    stats->exact = 0;
    for (std::size_t k = 0; k < candidates; ++k) stats->exact += want(k);
  }
  if (direction) *direction = best_v;
  return best;
}

}  // namespace

Q grasp_margin(const ContactSet& set, const Grasp& grasp, Wrench* direction) {
  const auto w = grasp_wrenches(set, grasp);
  return margin_of(w, direction);
}

Q grasp_margin_stats(const ContactSet& set, const Grasp& grasp, Wrench* direction, MarginStats* stats,
                     bool exhaustive) {
  return margin_of(grasp_wrenches(set, grasp), direction, stats, exhaustive);
}

GraspExplanation explain_grasp(const ContactSet& set, const Grasp& grasp, unsigned index_base) {
  GraspExplanation e;
  e.grasp = grasp;
  const std::vector<Wrench> w = grasp_wrenches(set, grasp);
  const std::size_t m = w.size();
  // certify_wrenches is cheap for a non-FC grasp (the first supporting plane) and slow for an FC
  // one (it builds the lambdas): ask it only for the separating plane.
  e.fc = positively_spans(w);
  const Certificate cert = e.fc ? Certificate{} : certify_wrenches(w);
  e.margin = margin_of(w, &e.direction);
  const auto name = [&](std::size_t k) { return wrench_name(grasp, k, index_base); };
  const auto contact = [&](std::size_t k) { return std::to_string(std::uint64_t{grasp[k]} + index_base); };
  const auto edge = [&](std::size_t k) {
    return std::string(k % 2 ? "right" : "left") + " edge of contact " + contact(k / 2);
  };
  const auto frictionless = [&](std::size_t k) { return is_zero(cross(w[2 * (k / 2)], w[2 * (k / 2) + 1])); };

  // Double copies to skip exact tests that cannot be zero: a double triple product or cross
  // product larger than 1e-10 times the product of the norms is far beyond its rounding error.
  // Bound (docs/filter.md's argument with nearest-rounded inputs): |fl(det) − det| ≤ 12u·P, where
  // P = Σ|terms| = |a|·(|b| ×₊ |c|) ≤ √2·‖a‖‖b‖‖c‖ (Cauchy–Schwarz), so the error is below
  // 3e-15·‖a‖‖b‖‖c‖; the computed norms are within 1e-15 relative. A value above 1e-10 of the
  // norm product is therefore nonzero exactly; anything else goes to the exact test. (The same
  // for the cross product, and for the point differences with the norm sums in place of norms.)
  struct D3 {
    double x, y, t;
  };
  std::vector<D3> wd(m);
  for (std::size_t k = 0; k < m; ++k) wd[k] = {w[k].x.get_d(), w[k].y.get_d(), w[k].t.get_d()};
  const auto dnorm = [](const D3& a) { return std::sqrt(a.x * a.x + a.y * a.y + a.t * a.t); };
  const auto dcross = [](const D3& a, const D3& b) {
    return D3{a.y * b.t - a.t * b.y, a.t * b.x - a.x * b.t, a.x * b.y - a.y * b.x};
  };
  const auto ddot = [](const D3& a, const D3& b) { return a.x * b.x + a.y * b.y + a.t * b.t; };
  const auto dsub = [](const D3& a, const D3& b) { return D3{a.x - b.x, a.y - b.y, a.t - b.t}; };
  // Only for moderate magnitudes (no overflow, underflow or subnormals); otherwise always exact.
  bool filter = true;
  for (const auto& x : wd) filter = filter && std::isfinite(dnorm(x)) && dnorm(x) > 1e-60 && dnorm(x) < 1e60;
  const auto may_be_zero_cross = [&](const D3& a, const D3& b) {
    return !filter || !(dnorm(dcross(a, b)) > 1e-10 * dnorm(a) * dnorm(b));
  };
  const auto may_be_zero_det = [&](const D3& a, const D3& b, const D3& c) {
    return !filter || !(std::abs(ddot(dcross(a, b), c)) > 1e-10 * dnorm(a) * dnorm(b) * dnorm(c));
  };
  // Points a, b, c, d coplanar: det[b-a, c-a, d-a], bounded by the sizes of the points (the
  // differences may cancel).
  const auto may_be_coplanar = [&](const D3& a, const D3& b, const D3& c, const D3& d) {
    const double na = dnorm(a);
    return !filter || !(std::abs(ddot(dcross(dsub(b, a), dsub(c, a)), dsub(d, a))) >
                        1e-10 * (na + dnorm(b)) * (na + dnorm(c)) * (na + dnorm(d)));
  };
  // Exact zeros among the wrenches: parallel pairs (other than a frictionless contact's own two
  // wrenches) and zero triple products of pairwise independent wrenches.
  std::vector<std::vector<char>> par(m, std::vector<char>(m, 0));
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      if (may_be_zero_cross(wd[a], wd[b]) && is_zero(cross(w[a], w[b]))) {
        par[a][b] = par[b][a] = 1;
        if (a / 2 != b / 2) e.parallel.push_back({a, b});
      }
  bool rank3 = false;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c) {
        if (!may_be_zero_det(wd[a], wd[b], wd[c]) || sgn(det(w[a], w[b], w[c])) != 0) {
          rank3 = true;
          continue;
        }
        if (par[a][b] || par[a][c] || par[b][c]) continue;
        e.zero_dets.push_back({a, b, c});
      }
  const bool tiny = abs_q(e.margin) < near_boundary_margin();
  // Wrench points (as points of R^3, the edge vectors as given) on one affine plane: the facets a
  // convex-hull implementation (qhull-style) decides with a rounded orientation test.
  std::vector<std::array<std::size_t, 4>> coplanar_points;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c)
        for (std::size_t d = c + 1; d < m; ++d) {
          if (!may_be_coplanar(wd[a], wd[b], wd[c], wd[d])) continue;
          const Wrench u = w[b] - w[a], x = w[c] - w[a], y = w[d] - w[a];
          if (is_zero(cross(u, x)) || is_zero(cross(u, y)) || is_zero(cross(x, y))) continue;
          if (sgn(det(u, x, y)) == 0 && sgn(det(w[b], w[c], w[d])) != 0) coplanar_points.push_back({a, b, c, d});
        }

  std::vector<std::string> zero_lines;
  for (const auto& [a, b, c] : e.zero_dets) {
    std::string s = "exact zero: det[" + name(a) + ", " + name(b) + ", " + name(c) + "] = 0: ";
    // Two wrenches of one contact with friction span the wrenches through its point.
    if (a / 2 == b / 2 && !frictionless(a))
      s += "the line of the " + edge(c) + " passes exactly through contact " + contact(a / 2);
    else if (b / 2 == c / 2 && !frictionless(b))
      s += "the line of the " + edge(a) + " passes exactly through contact " + contact(b / 2);
    else
      s += "the lines of the " + edge(a) + ", the " + edge(b) + " and the " + edge(c) +
           " meet in one point (or are parallel)";
    zero_lines.push_back(s);
  }
  for (const auto& [a, b] : e.parallel)
    zero_lines.push_back("exact zero: " + name(a) + " x " + name(b) + " = 0: the " + edge(a) + " and the " + edge(b) +
                         " act along one line");

  if (e.fc) {
    if (!e.zero_dets.empty() || !e.parallel.empty()) {
      e.key = "fc-zero";
      e.reason = "force closure with exact zero triple products (a cone edge through another contact, "
                 "concurrent edge lines or a shared line of action), where a sign of 0 taken as + or - "
                 "flips the answer";
    } else if (tiny) {
      e.key = "fc-near-boundary";
      e.reason = "force closure by a margin below 1e-9: closer to the boundary than a tolerance or "
                 "rounding can resolve";
    } else if (!coplanar_points.empty()) {
      e.key = "fc-hull-degenerate";
      e.reason = "force closure by a clear margin, but 4 wrench points lie on one plane (as points): a "
                 "convex-hull test loses or invents that facet to rounding";
    } else {
      e.key = "fc";
      e.reason = "force closure by a clear margin: no tolerance on the FC test explains the miss (look "
                 "for a bug or a degenerate step in the implementation)";
    }
    e.details.push_back("force closure: sum lambda*w = 0 with every lambda > 0 and three independent wrenches");
    e.details.push_back("weakest direction v = " + vec_text(e.direction) +
                        ": the most opposing wrench w has -v.w/|w|_1 = the margin");
  } else {
    e.plane = cert.normal;
    for (std::size_t k = 0; k < m; ++k)
      if (sgn(dot(cert.normal, w[k])) == 0) e.on_plane.push_back(k);
    if (!rank3) {
      e.key = "rank-deficient";
      e.reason = "all boundary wrenches lie in one plane through the origin (rank <= 2: e.g. frictionless "
                 "contacts, or all edge lines through one point)";
    } else if (sgn(e.margin) == 0) {
      e.key = "on-boundary";
      e.reason = e.on_plane.size() >= 3
                     ? "on the force-closure boundary (3+ wrenches on the separating plane)"
                     : "on the force-closure boundary (opposite wrenches on one line of action)";
    } else if (tiny) {
      e.key = "near-boundary";
      e.reason = "not force closure by a margin below 1e-9: closer to the boundary than a tolerance or "
                 "rounding can resolve";
    } else if (!coplanar_points.empty()) {
      e.key = "hull-degenerate";
      e.reason = "not force closure by a clear margin, but 4 wrench points lie on one plane (as points): "
                 "a convex-hull test loses that facet to rounding";
    } else {
      e.key = "not-fc";
      e.reason = "not force closure by a clear margin: no tolerance on the FC test explains it (look for "
                 "a bug or a degenerate step in the implementation)";
    }
    e.details.push_back("not force closure: v.w >= 0 for every boundary wrench w, v = " + vec_text(cert.normal));
    std::string on;
    for (std::size_t k : e.on_plane) on += (on.empty() ? "" : ", ") + name(k);
    e.details.push_back(on.empty() ? "no boundary wrench lies on the plane v.w = 0"
                                   : "on the plane v.w = 0: " + on);
    if (e.key == "on-boundary")
      e.details.push_back("degenerate: no v has v.w > 0 for every wrench, so the grasp sits exactly on the "
                          "force-closure boundary, where a tolerance or rounding of any size turns it FC");
    else if (e.key == "rank-deficient")
      e.details.push_back("degenerate: every triple product of the grasp's wrenches is exactly 0");
    const Wrench& v = cert.normal;
    if (sgn(v.t) != 0) {
      // v.w = v_t * ((p - q) x f) with q = (-v_y/v_t, v_x/v_t): every edge turns the object the
      // same way about q.
      const Q qx = -v.y / v.t, qy = v.x / v.t;
      e.details.push_back(std::string("pivot ") + point_text(qx, qy) + ": every friction-cone edge turns the object " +
                          (sgn(v.t) > 0 ? "counter-clockwise" : "clockwise") +
                          " about it or passes through it" + (on.empty() ? "" : " (" + on + " pass through it)"));
    } else {
      e.details.push_back("direction " + point_text(v.x, v.y) +
                          ": no friction-cone edge has a component against it (the object can slide that way)");
    }
  }
  for (auto& s : zero_lines) e.details.push_back(std::move(s));
  for (const auto& q : coplanar_points)
    e.details.push_back("coplanar points: " + name(q[0]) + ", " + name(q[1]) + ", " + name(q[2]) + ", " + name(q[3]) +
                        " lie on one plane not through the origin (det[w_b - w_a, w_c - w_a, w_d - w_a] = 0)");
  // The thesis conditions sit on their boundaries only through exact zeros.
  if (!e.zero_dets.empty() || !e.parallel.empty() || sgn(e.margin) == 0 || !rank3)
    e.conditions = thesis_conditions(set, grasp);
  for (auto& c : e.conditions) c = shift_contact_numbers(c, index_base);
  return e;
}

std::vector<std::string> explanation_lines(const GraspExplanation& e, bool conditions) {
  std::vector<std::string> out;
  out.push_back("reason " + e.key + ": " + e.reason);
  out.push_back("margin " + e.margin.get_str() + " (~" + to_decimal(e.margin) + ")");
  for (const auto& d : e.details) out.push_back(d);
  if (conditions)
    for (const auto& c : e.conditions) out.push_back("condition " + c);
  return out;
}

std::vector<std::string> explain_not_fc(const ContactSet& set, const Grasp& grasp) {
  return explanation_lines(explain_grasp(set, grasp));
}
std::vector<std::string> explain_fc(const ContactSet& set, const Grasp& grasp) {
  return explanation_lines(explain_grasp(set, grasp));
}

// =============================================================================================
// Tolerance band
// =============================================================================================

bool MarginTolerance::tolerates(const Q& margin) const {
  if (sgn(margin) == 0) return zero;
  return band && abs_q(margin) <= *band;
}

std::string MarginTolerance::describe() const {
  if (!band) return zero ? "margin exactly 0 (--tolerate-zero)" : "nothing";
  return "0 < |margin| <= " + band->get_str() + " (--tolerate-margin)" +
         (zero ? ", and margin exactly 0 (--tolerate-zero)" : "");
}

// =============================================================================================
// Verification
// =============================================================================================

Verification::Verification(const ContactSet& set, std::size_t arity, std::size_t max_detailed_duplicates)
    : set_(&set), arity_(arity), truth_(compute_truth(set, arity)), max_dups_(max_detailed_duplicates) {
  seen_.assign((truth_.slots() + 63) / 64, 0);
}

void Verification::add(const std::uint32_t* g, std::uint64_t line) {
  ++counts_.reported;
  const std::uint64_t s = truth_.find(g);
  if (s == TruthSet::npos) {
    extras_.push_back({truth_.key(g), line});
    return;
  }
  std::uint64_t& word = seen_[s / 64];
  const std::uint64_t bit = std::uint64_t{1} << (s % 64);
  if (!(word & bit)) {
    word |= bit;
    if (one_pass_) first_lines_.emplace_back(s, line);
    return;
  }
  ++counts_.duplicate_lines;
  const std::uint64_t k = truth_.key(g);
  auto it = dup_times_.find(k);
  if (it != dup_times_.end()) {
    ++it->second;
  } else {
    // First repeat of this grasp? dup_lines_ remembers the detailed ones; beyond the cap a second
    // bitset would be needed to count distinct grasps exactly: we keep one lazily.
    if (dup_bits_.empty()) dup_bits_.assign(seen_.size(), 0);
    std::uint64_t& dw = dup_bits_[s / 64];
    if (!(dw & bit)) {
      dw |= bit;
      ++counts_.duplicate_grasps;
      if (dup_times_.size() < max_dups_) {
        dup_times_.emplace(k, 2);
        dup_lines_.emplace(k, std::vector<std::uint64_t>{});
      }
    }
  }
  if (one_pass_) {
    // The repeats are noted as they come; the first listing is looked up in finish().
    const auto dl = dup_lines_.find(k);
    if (dl != dup_lines_.end() && dl->second.size() + 1 < kDuplicateLines) dl->second.push_back(line);
  }
}

void Verification::finish() {
  if (finished_) return;
  finished_ = true;
  std::sort(extras_.begin(), extras_.end(),
            [](const Extra& a, const Extra& b) { return a.key != b.key ? a.key < b.key : a.line < b.line; });
  for (std::size_t i = 0; i < extras_.size();) {
    std::size_t j = i + 1;
    while (j < extras_.size() && extras_[j].key == extras_[i].key) ++j;
    ++counts_.extra;
    if (j - i > 1) {
      ++counts_.duplicate_grasps;
      counts_.duplicate_lines += j - i - 1;
    }
    i = j;
  }
  std::uint64_t agree = 0;
  for (std::uint64_t word : seen_) agree += static_cast<std::uint64_t>(__builtin_popcountll(word));
  counts_.agree = agree;
  counts_.missing = subset_ ? 0 : truth_.size() - agree;
  counts_.unlisted = subset_ ? truth_.size() - agree : 0;
  if (one_pass_ && !dup_lines_.empty()) {
    std::sort(first_lines_.begin(), first_lines_.end());
    for (auto& [k, lines] : dup_lines_) {
      std::uint32_t g[3];
      truth_.unkey(k, g);
      const std::uint64_t slot = truth_.find(g);
      const auto it = std::lower_bound(first_lines_.begin(), first_lines_.end(), std::make_pair(slot, std::uint64_t{0}));
      if (it != first_lines_.end() && it->first == slot) lines.insert(lines.begin(), it->second);
    }
  }
  std::vector<std::pair<std::uint64_t, std::uint64_t>>().swap(first_lines_);
}

void Verification::apply_tolerance(const MarginTolerance& tolerance) {
  tolerance_ = tolerance;
  if (!tolerance.active()) return;
  std::vector<std::uint64_t> keys;
  for_each_difference([&](const std::uint32_t* g, bool missing, std::uint64_t) {
    if (!tolerance.tolerates(grasp_margin(*set_, Grasp(g, g + arity_)))) return;
    keys.push_back(truth_.key(g));
    if (missing) {
      --counts_.missing;
      ++counts_.tolerated_missing;
    } else {
      --counts_.extra;
      ++counts_.tolerated_extra;
    }
  });
  tolerated_.insert(tolerated_.end(), keys.begin(), keys.end());
  std::sort(tolerated_.begin(), tolerated_.end());
  tolerated_.erase(std::unique(tolerated_.begin(), tolerated_.end()), tolerated_.end());
}

bool Verification::tolerated(const std::uint32_t* g) const {
  return !tolerated_.empty() && std::binary_search(tolerated_.begin(), tolerated_.end(), truth_.key(g));
}

void Verification::note_line(const std::uint32_t* g, std::uint64_t line) {
  const auto it = dup_lines_.find(truth_.key(g));
  if (it != dup_lines_.end() && it->second.size() < kDuplicateLines) it->second.push_back(line);
}

std::vector<Verification::Duplicate> Verification::duplicates() const {
  std::vector<Duplicate> out;
  std::uint32_t g[3];
  for (const auto& [k, times] : dup_times_) {
    Duplicate d;
    truth_.unkey(k, g);
    d.grasp.assign(g, g + arity_);
    d.times = times;
    d.lines = dup_lines_.at(k);
    std::sort(d.lines.begin(), d.lines.end());
    out.push_back(std::move(d));
  }
  std::size_t extra_dups = 0;
  for (std::size_t i = 0; i < extras_.size() && extra_dups < max_dups_;) {
    std::size_t j = i + 1;
    while (j < extras_.size() && extras_[j].key == extras_[i].key) ++j;
    if (j - i > 1) {
      Duplicate d;
      truth_.unkey(extras_[i].key, g);
      d.grasp.assign(g, g + arity_);
      d.times = j - i;
      for (std::size_t t = i; t < j && d.lines.size() < kDuplicateLines; ++t) d.lines.push_back(extras_[t].line);
      out.push_back(std::move(d));
      ++extra_dups;
    }
    i = j;
  }
  std::sort(out.begin(), out.end(), [](const Duplicate& a, const Duplicate& b) { return a.grasp < b.grasp; });
  return out;
}

// =============================================================================================
// In-memory API
// =============================================================================================

VerifyReport verify_grasps(const ContactSet& set, const std::vector<ReportedGrasp>& reported,
                           std::size_t arity, std::size_t max_explained) {
  Verification v(set, arity, max_explained);
  std::vector<std::vector<std::uint32_t>> sorted;
  sorted.reserve(reported.size());
  for (const auto& r : reported) {
    Grasp g = r.grasp;
    std::sort(g.begin(), g.end());
    if (g.size() != arity) throw std::invalid_argument("verify_grasps: a grasp of the wrong size");
    for (std::size_t a = 0; a < g.size(); ++a)
      if (g[a] >= set.size() || (a && g[a] == g[a - 1]))
        throw std::invalid_argument("verify_grasps: a grasp with a repeated or out-of-range index");
    v.add(g.data(), r.line);
    sorted.push_back(std::move(g));
  }
  v.finish();
  if (v.wants_second_pass())
    for (std::size_t k = 0; k < sorted.size(); ++k) v.note_line(sorted[k].data(), reported[k].line);
  VerifyReport out;
  out.missing = v.counts().missing;
  out.extra = v.counts().extra;
  out.agree = v.counts().agree;
  std::size_t explained = 0;
  v.for_each_difference([&](const std::uint32_t* g, bool missing, std::uint64_t) {
    Difference d;
    d.grasp.assign(g, g + arity);
    d.missing = missing;
    if (explained < max_explained) {
      d.reasons = explanation_lines(explain_grasp(set, d.grasp));
      ++explained;
    }
    out.differences.push_back(std::move(d));
  });
  for (const auto& d : v.duplicates()) {
    VerifyReport::Duplicate x;
    x.grasp = d.grasp;
    x.lines.assign(d.lines.begin(), d.lines.end());
    out.duplicates.push_back(std::move(x));
  }
  return out;
}

}  // namespace exactgrasp
