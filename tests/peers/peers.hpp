// Outside-style peers: small force-closure enumerators written the way users write them, in
// doubles with a tolerance, independent of exactgrasp's code (they read only the contact set's
// positions and friction-cone edges, converted to double as a user's parser would). The verifier
// must report exactly their errors (tests/test_verify_peers.cpp).
//
//  (i)   hull     "the origin is strictly inside the convex hull of the six wrenches": a brute-force
//                 3-D hull (every triple of points spanning a supporting plane is a facet plane).
//  (ii)  lp       "some lambda >= 1 has sum lambda*w = 0" (a strictly positive combination, the
//                 Farkas alternative of a separating plane) by a hand-written phase-1 simplex, plus
//                 a rank test.
//  (iii) det      "no plane through two wrenches has all the others on one side": determinant signs
//                 with an epsilon relative to the wrenches' sizes.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "exactgrasp/exact/contact.hpp"

namespace peers {

struct V3 {
  double x, y, t;
};
inline V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.t - b.t}; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.t - a.t * b.y, a.t * b.x - a.x * b.t, a.x * b.y - a.y * b.x}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.t * b.t; }
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }

// The boundary wrenches of a grasp, as a user computes them: w = (f_x, f_y, p_x f_y - p_y f_x).
inline std::vector<V3> wrenches(const exactgrasp::ContactSet& set, const std::vector<std::uint32_t>& g) {
  std::vector<V3> w;
  for (auto c : g) {
    const auto& k = set.contacts[c];
    const double px = k.p.x.get_d(), py = k.p.y.get_d();
    for (const auto* e : {&k.left, &k.right}) {
      const double fx = e->x.get_d(), fy = e->y.get_d();
      w.push_back({fx, fy, px * fy - py * fx});
    }
  }
  return w;
}

// (i) The origin strictly inside the hull of the points, with an absolute epsilon. `naive` also
// tests the three points that define the plane (their rounded offsets are ±tiny, not 0): a common
// bug that loses facets at eps = 0 on any input.
inline bool hull_fc(const std::vector<V3>& w, double eps, bool naive = false) {
  const std::size_t m = w.size();
  bool facet = false;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c) {
        const V3 n = cross(sub(w[b], w[a]), sub(w[c], w[a]));
        if (norm(n) <= eps) continue;  // collinear points
        bool pos = false, neg = false;
        for (std::size_t k = 0; k < m; ++k) {
          if (!naive && (k == a || k == b || k == c)) continue;
          const double s = dot(n, sub(w[k], w[a]));
          pos |= s > eps;
          neg |= s < -eps;
        }
        if (pos && neg) continue;  // not a supporting plane
        if (!pos && !neg) return false;  // every point on one plane: the hull is flat
        facet = true;
        const double o = dot(n, sub(V3{0, 0, 0}, w[a]));  // the origin's side
        if (pos ? !(o > eps) : !(o < -eps)) return false;
      }
  return facet;
}

// (ii) Phase-1 simplex: is there mu >= 0 with sum mu_k w_k = -sum w_k (lambda = 1 + mu)? Plus rank 3.
inline bool lp_fc(const std::vector<V3>& w, double tol) {
  const std::size_t m = w.size();
  // Rank: some 3x3 determinant clearly nonzero.
  bool rank3 = false;
  for (std::size_t a = 0; a < m && !rank3; ++a)
    for (std::size_t b = a + 1; b < m && !rank3; ++b)
      for (std::size_t c = b + 1; c < m && !rank3; ++c) rank3 = std::abs(dot(cross(w[a], w[b]), w[c])) > tol;
  if (!rank3) return false;
  const std::size_t rows = 3, cols = m + rows;  // mu_k, then artificials
  std::vector<std::vector<double>> T(rows, std::vector<double>(cols + 1, 0.0));
  for (std::size_t r = 0; r < rows; ++r) {
    double rhs = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const double v = r == 0 ? w[k].x : r == 1 ? w[k].y : w[k].t;
      T[r][k] = v;
      rhs -= v;
    }
    T[r][cols] = rhs;
    if (rhs < 0)
      for (auto& x : T[r]) x = -x;
    T[r][m + r] = 1;
  }
  std::vector<std::size_t> basis = {m, m + 1, m + 2};
  for (int iter = 0; iter < 100; ++iter) {
    // Reduced costs of the phase-1 objective (sum of artificials): c_j - sum over rows.
    std::size_t enter = cols;
    for (std::size_t j = 0; j < cols && enter == cols; ++j) {
      if (std::find(basis.begin(), basis.end(), j) != basis.end()) continue;
      double rc = j >= m ? 1.0 : 0.0;
      for (std::size_t r = 0; r < rows; ++r)
        if (basis[r] >= m) rc -= T[r][j];
      if (rc < -tol) enter = j;  // Bland: the first improving column
    }
    if (enter == cols) break;
    std::size_t leave = rows;
    double best = 0;
    for (std::size_t r = 0; r < rows; ++r)
      if (T[r][enter] > tol) {
        const double ratio = T[r][cols] / T[r][enter];
        if (leave == rows || ratio < best - 1e-15 || (std::abs(ratio - best) <= 1e-15 && basis[r] < basis[leave]))
          leave = r, best = ratio;
      }
    if (leave == rows) break;  // unbounded: cannot happen in phase 1
    const double piv = T[leave][enter];
    for (auto& x : T[leave]) x /= piv;
    for (std::size_t r = 0; r < rows; ++r)
      if (r != leave && T[r][enter] != 0) {
        const double f = T[r][enter];
        for (std::size_t j = 0; j <= cols; ++j) T[r][j] -= f * T[leave][j];
      }
    basis[leave] = enter;
  }
  double infeasibility = 0;
  for (std::size_t r = 0; r < rows; ++r)
    if (basis[r] >= m) infeasibility += T[r][cols];
  return infeasibility <= tol;
}

// (iii) Determinant signs with a relative epsilon.
inline bool det_fc(const std::vector<V3>& w, double eps) {
  const std::size_t m = w.size();
  bool spanning_pair = false;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      const V3 n = cross(w[a], w[b]);
      if (norm(n) <= eps * norm(w[a]) * norm(w[b])) continue;  // parallel
      bool pos = false, neg = false;
      for (std::size_t c = 0; c < m; ++c) {
        if (c == a || c == b) continue;
        const double s = dot(n, w[c]), scale = eps * norm(w[a]) * norm(w[b]) * norm(w[c]);
        pos |= s > scale;
        neg |= s < -scale;
      }
      if (!(pos && neg)) return false;  // all on one side: a separating plane
      spanning_pair = true;
    }
  return spanning_pair;
}

enum class Kind { hull, lp, det, naive_hull };
inline const char* name(Kind k) {
  return k == Kind::hull ? "hull" : k == Kind::lp ? "lp" : k == Kind::det ? "det" : "naive hull";
}

// Every triple the peer calls FC, in lexicographic order.
inline std::vector<std::array<std::uint32_t, 3>> fc_triples(const exactgrasp::ContactSet& set, Kind kind, double eps) {
  std::vector<std::array<std::uint32_t, 3>> out;
  const auto n = static_cast<std::uint32_t>(set.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k) {
        const auto w = wrenches(set, {i, j, k});
        const bool fc = kind == Kind::hull         ? hull_fc(w, eps)
                        : kind == Kind::naive_hull ? hull_fc(w, eps, true)
                        : kind == Kind::lp         ? lp_fc(w, eps)
                                                   : det_fc(w, eps);
        if (fc) out.push_back({i, j, k});
      }
  return out;
}

}  // namespace peers
