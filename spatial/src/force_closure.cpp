#include "exactgrasp/spatial/force_closure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>

#include "simplex.hpp"

namespace exactgrasp::spatial {

namespace {

// ---- fraction-free (Bareiss) Gauss–Jordan on integer matrices ----

// An integer matrix, row-major.
struct ZMatrix {
  std::size_t rows = 0, cols = 0;
  std::vector<mpz_class> a;
  ZMatrix(std::size_t r, std::size_t c) : rows(r), cols(c), a(r * c) {}
  mpz_class& at(std::size_t i, std::size_t j) { return a[i * cols + j]; }
};

// Reduces M in place by fraction-free Gauss–Jordan over its first `pivot_cols` columns, taking as
// pivots the columns that raise the rank, left to right. Afterwards row i (< rank) has its pivot in
// column piv[i], every pivot equals the same nonzero d (returned through *d), and the other entries
// of pivot columns are 0. Returns the pivot columns.
__extension__ typedef __int128 I128;  // GCC/Clang: products of two int64 values, exactly
constexpr std::int64_t kSmall = std::int64_t{1} << 62;  // |entries| below this: |p·a − f·b| < 2^125

// gauss_jordan in int64 with 128-bit products, when every entry and every result is below 2^62 in
// magnitude (small contact coordinates: grids, boxes, axis normals); false, M untouched, otherwise.
bool gauss_jordan_small(ZMatrix& M, std::size_t pivot_cols, mpz_class* d, std::vector<std::size_t>* piv) {
  thread_local std::vector<std::int64_t> a;
  a.resize(M.a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!mpz_fits_slong_p(M.a[k].get_mpz_t())) return false;
    a[k] = mpz_get_si(M.a[k].get_mpz_t());
    if (a[k] >= kSmall || a[k] <= -kSmall) return false;
  }
  const auto at = [&](std::size_t i, std::size_t j) -> std::int64_t& { return a[i * M.cols + j]; };
  piv->clear();
  std::int64_t prev = 1;
  std::size_t k = 0;
  for (std::size_t c = 0; c < pivot_cols && k < M.rows; ++c) {
    std::size_t r = k;
    while (r < M.rows && at(r, c) == 0) ++r;
    if (r == M.rows) continue;
    if (r != k)
      for (std::size_t j = 0; j < M.cols; ++j) std::swap(at(r, j), at(k, j));
    const std::int64_t p = at(k, c);
    for (std::size_t i = 0; i < M.rows; ++i) {
      if (i == k) continue;
      const std::int64_t f = at(i, c);
      for (std::size_t j = 0; j < M.cols; ++j) {
        if (j == c) continue;
        const I128 q = (static_cast<I128>(p) * at(i, j) - static_cast<I128>(f) * at(k, j)) / prev;  // exact
        if (q >= kSmall || q <= -kSmall) return false;
        at(i, j) = static_cast<std::int64_t>(q);
      }
      at(i, c) = 0;
    }
    prev = p;
    piv->push_back(c);
    ++k;
  }
  for (std::size_t e = 0; e < a.size(); ++e) M.a[e] = static_cast<long>(a[e]);
  *d = static_cast<long>(prev);
  return true;
}

std::vector<std::size_t> gauss_jordan(ZMatrix& M, std::size_t pivot_cols, mpz_class* d) {
  std::vector<std::size_t> piv;
  if (gauss_jordan_small(M, pivot_cols, d, &piv)) return piv;
  piv.clear();
  mpz_class prev = 1, t;
  std::size_t k = 0;
  for (std::size_t c = 0; c < pivot_cols && k < M.rows; ++c) {
    std::size_t r = k;
    while (r < M.rows && sgn(M.at(r, c)) == 0) ++r;
    if (r == M.rows) continue;
    if (r != k)
      for (std::size_t j = 0; j < M.cols; ++j) std::swap(M.at(r, j), M.at(k, j));
    const mpz_class p = M.at(k, c);
    for (std::size_t i = 0; i < M.rows; ++i) {
      if (i == k) continue;
      const mpz_class f = M.at(i, c);
      for (std::size_t j = 0; j < M.cols; ++j) {
        if (j == c) continue;
        t = p * M.at(i, j) - f * M.at(k, j);
        mpz_divexact(M.at(i, j).get_mpz_t(), t.get_mpz_t(), prev.get_mpz_t());
      }
      M.at(i, c) = 0;  // (the earlier pivots become p through the formula above)
    }
    prev = p;
    piv.push_back(c);
    ++k;
  }
  *d = prev;
  return piv;
}

// The coprime integer vector positively proportional to v ≠ 0.
template <int D>
void make_primitive(ZVector<D>& v) {
  mpz_class g = 0;
  for (const auto& x : v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
  if (g > 1)
    for (auto& x : v) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
}

void make_coprime(std::vector<mpz_class>& v) {
  mpz_class g = 0;
  for (const auto& x : v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
  if (g > 1)
    for (auto& x : v) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
}

// A nonzero v with v·r = 0 for every row r (k rows of Z^D, rank < D), from the first free column;
// nullopt if the rows have rank D.
template <int D>
std::optional<ZVector<D>> null_vector(const std::vector<const ZVector<D>*>& rows) {
  ZMatrix M(rows.size(), D);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < D; ++j) M.at(i, j) = (*rows[i])[j];
  mpz_class d;
  const auto piv = gauss_jordan(M, D, &d);
  if (piv.size() == D) return std::nullopt;
  std::size_t f = 0;
  while (std::find(piv.begin(), piv.end(), f) != piv.end()) ++f;
  ZVector<D> v{};
  v[f] = piv.empty() ? mpz_class(1) : d;
  for (std::size_t i = 0; i < piv.size(); ++i) v[piv[i]] = -M.at(i, f);
  make_primitive<D>(v);
  return v;
}

// The positions (ascending) of the lexicographically first D independent wrenches, or fewer if
// the wrenches have rank < D.
template <int D>
std::vector<std::size_t> first_basis(std::span<const ZVector<D>> w) {
  ZMatrix M(D, w.size());
  for (std::size_t k = 0; k < w.size(); ++k)
    for (std::size_t i = 0; i < D; ++i) M.at(i, k) = w[k][i];
  mpz_class d;
  return gauss_jordan(M, w.size(), &d);
}

template <int D>
std::array<std::uint32_t, D> as_basis(const std::vector<std::size_t>& b) {
  std::array<std::uint32_t, D> out{};
  for (std::size_t i = 0; i < D; ++i) out[i] = static_cast<std::uint32_t>(b[i]);
  return out;
}

// v·ŵ_k >= 0 for all k (after flipping v if every product is <= 0): v is then a not-FC normal.
template <int D>
bool orient_separating(ZVector<D>& v, std::span<const ZVector<D>> w) {
  int seen = 0;
  mpz_class s;
  for (const auto& x : w) {
    s = dot(v, x);
    const int g = sgn(s);
    if (g == 0) continue;
    if (seen == 0) seen = g;
    else if (g != seen) return false;
  }
  if (seen < 0)
    for (auto& x : v) x = -x;
  return !is_zero(v);
}

// ---- the double proposal ----

int dsign(double x) { return x > 1e-9 ? 1 : (x < -1e-9 ? -1 : 0); }
struct DoubleSign {
  int operator()(double x) const { return dsign(x); }
};
struct ExactSign {
  int operator()(const Q& x) const { return sgn(x); }
};

// The proposal's verdict, verified exactly into *out; false if it does not verify.
template <int D>
bool try_proposal(std::span<const ZVector<D>> w, std::span<const Scaled<D>> s, Decision<D>* out) {
  const std::size_t n = w.size();
  for (const auto& x : s)
    if (!x.finite) return false;
  std::vector<double> A(D * n), b(D, 0.0);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < D; ++i) {
      A[i * n + k] = s[k].w[i];
      b[i] -= s[k].w[i];
    }
  detail::Phase1<double, DoubleSign> lp(A, b, D, n, DoubleSign{});
  if (!lp.run(50 * (n + D))) return false;
  if (lp.feasible()) {
    lp.drive_out_artificials();
    std::vector<std::size_t> basis(lp.basis().begin(), lp.basis().end());
    for (auto c : basis)
      if (c >= n) return false;  // a redundant row: rank < D in doubles; let the exact path say
    std::sort(basis.begin(), basis.end());
    // Exact: the nonbasic wrenches at weight 2^(E - e_k) (the double vertex's λ = 1 in the scaled
    // wrenches), the basic ones solved for: B x = -Σ 2^(E - e_k) ŵ_k.
    long top = s[0].exponent;
    for (const auto& x : s) top = std::max(top, x.exponent);
    std::vector<char> in_basis(n, 0);
    for (auto c : basis) in_basis[c] = 1;
    ZMatrix M(D, D + 1);
    std::vector<mpz_class> weight(n);
    for (std::size_t k = 0; k < n; ++k) {
      if (in_basis[k]) continue;
      weight[k] = mpz_class(1) << static_cast<unsigned long>(top - s[k].exponent);
      for (std::size_t i = 0; i < D; ++i) M.at(i, D) -= weight[k] * w[k][i];
    }
    for (std::size_t j = 0; j < D; ++j)
      for (std::size_t i = 0; i < D; ++i) M.at(i, j) = w[basis[j]][i];
    mpz_class d;
    if (gauss_jordan(M, D, &d).size() != D) return false;
    const int sd = sgn(d);
    for (std::size_t j = 0; j < D; ++j) {
      if (sgn(M.at(j, D)) != sd) return false;  // λ_B must be strictly positive
      weight[basis[j]] = sd > 0 ? M.at(j, D) : mpz_class(-M.at(j, D));
    }
    const mpz_class ad = abs(d);
    for (std::size_t k = 0; k < n; ++k)
      if (!in_basis[k]) weight[k] *= ad;
    make_coprime(weight);
    out->fc = true;
    out->lambda = std::move(weight);
    out->basis = as_basis<D>(basis);
    return true;
  }
  // Not FC in doubles: a vertex of {v : v·w_k >= 0, v·Σ_k w_k = 1} (an extreme ray of the dual cone,
  // so a facet normal of the wrenches' cone: tight on D−1 independent wrenches), by a second double
  // phase 1 with v = v⁺ − v⁻ and slacks; its tight wrenches, tightest first, give the exact normal.
  const std::size_t rows_n = n + 1, cols = 2 * D + n;
  std::vector<double> V(rows_n * cols, 0.0), rhs(rows_n, 0.0);
  rhs[n] = 1;
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < D; ++i) {
      V[k * cols + i] = s[k].w[i];
      V[k * cols + D + i] = -s[k].w[i];
      V[n * cols + i] += s[k].w[i];
      V[n * cols + D + i] -= s[k].w[i];
    }
    V[k * cols + 2 * D + k] = -1;
  }
  detail::Phase1<double, DoubleSign> dual(V, rhs, rows_n, cols, DoubleSign{});
  if (!dual.run(50 * (rows_n + cols)) || !dual.feasible()) return false;
  const auto vertex = dual.solution();
  std::array<double, D> y{};
  for (std::size_t i = 0; i < D; ++i) y[i] = vertex[i] - vertex[D + i];
  std::vector<std::pair<double, std::size_t>> order(n);
  for (std::size_t k = 0; k < n; ++k) {
    double p = 0;
    for (std::size_t i = 0; i < D; ++i) p += y[i] * s[k].w[i];
    order[k] = {std::abs(p), k};
  }
  std::sort(order.begin(), order.end());
  std::vector<std::array<double, D>> q;  // Gram–Schmidt of the chosen ones
  std::vector<const ZVector<D>*> rows;
  for (const auto& [p, k] : order) {
    if (rows.size() + 1 == D) break;
    std::array<double, D> v = s[k].w;
    for (const auto& u : q) {
      double c = 0;
      for (std::size_t i = 0; i < D; ++i) c += u[i] * v[i];
      for (std::size_t i = 0; i < D; ++i) v[i] -= c * u[i];
    }
    double len = 0;
    for (double x : v) len += x * x;
    if (len < 1e-16) continue;
    len = std::sqrt(len);
    for (double& x : v) x /= len;
    q.push_back(v);
    rows.push_back(&w[k]);
  }
  if (rows.size() + 1 != D) return false;
  auto v = null_vector<D>(rows);
  if (!v || !orient_separating<D>(*v, w)) return false;
  out->fc = false;
  out->normal = *v;
  return true;
}

// ---- the exact LP ----

template <int D>
Decision<D> decide_exact(std::span<const ZVector<D>> w) {
  Decision<D> out;
  const auto piv = first_basis<D>(w);
  if (piv.size() < D) {  // rank < D: a v orthogonal to every wrench
    std::vector<const ZVector<D>*> rows;
    for (auto k : piv) rows.push_back(&w[k]);
    out.normal = *null_vector<D>(rows);
    return out;
  }
  const std::size_t n = w.size();
  std::vector<Q> A(D * n), b(D);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < D; ++i) {
      A[i * n + k] = w[k][i];
      b[i] -= w[k][i];
    }
  detail::Phase1<Q, ExactSign> lp(A, b, D, n, ExactSign{});
  lp.run(SIZE_MAX);
  if (lp.feasible()) {  // λ = 1 + x > 0 with Σ λ ŵ = 0
    const auto x = lp.solution();
    mpz_class l = 1;
    for (const auto& q : x) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q.get_den_mpz_t());
    out.fc = true;
    out.lambda.resize(n);
    for (std::size_t k = 0; k < n; ++k) out.lambda[k] = mpz_class((1 + x[k]) * l);
    make_coprime(out.lambda);
    out.basis = as_basis<D>(piv);
    return out;
  }
  const auto y = lp.farkas();
  mpz_class l = 1;
  for (const auto& q : y) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q.get_den_mpz_t());
  for (std::size_t i = 0; i < D; ++i) out.normal[i] = mpz_class(y[i] * l);
  make_primitive<D>(out.normal);
  return out;
}

}  // namespace

template <int D>
ZVector<D> primitive(const QVector<D>& w) {
  mpz_class l = 1;
  for (const auto& q : w) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q.get_den_mpz_t());
  ZVector<D> z;
  for (std::size_t i = 0; i < D; ++i) z[i] = mpz_class(w[i] * l);
  make_primitive<D>(z);
  return z;
}

template <int D>
Scaled<D> scaled(const ZVector<D>& w) {
  Scaled<D> s;
  std::size_t bits = 0;
  for (const auto& x : w) bits = std::max(bits, mpz_sizeinbase(x.get_mpz_t(), 2));
  s.exponent = static_cast<long>(bits);
  if (bits > 1000) {
    s.finite = false;
    return s;
  }
  for (std::size_t i = 0; i < D; ++i) {
    long e = 0;
    const double m = mpz_get_d_2exp(&e, w[i].get_mpz_t());  // |m| in [1/2, 1), value m·2^e
    s.w[i] = sgn(w[i]) == 0 ? 0.0 : std::ldexp(m, static_cast<int>(e - s.exponent));
  }
  return s;
}

template <int D>
Decision<D> decide(std::span<const ZVector<D>> w, Method method, std::span<const Scaled<D>> hint) {
  for (const auto& x : w)
    if (is_zero(x)) throw std::invalid_argument("decide: a zero wrench");
  Decision<D> out;
  if (method == Method::filtered) {
    std::vector<Scaled<D>> own;
    if (hint.size() != w.size()) {
      own.reserve(w.size());
      for (const auto& x : w) own.push_back(scaled<D>(x));
      hint = own;
    }
    out.by_filter = try_proposal<D>(w, hint, &out);
  }
  if (!out.by_filter) out = decide_exact<D>(w);
  if (out.fc && out.by_filter) out.basis = as_basis<D>(first_basis<D>(w));  // the canonical basis
  if (auto why = check_decision<D>(out, w))
    throw std::logic_error("spatial force closure: the certificate does not hold: " + *why);
  return out;
}

template <int D>
std::optional<std::string> check_decision(const Decision<D>& d, std::span<const ZVector<D>> w) {
  if (d.fc) {
    if (d.lambda.size() != w.size()) return "one lambda per wrench is needed";
    ZVector<D> sum{};
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (sgn(d.lambda[k]) <= 0) return "lambda " + std::to_string(k) + " is not > 0";
      for (std::size_t i = 0; i < D; ++i) sum[i] += d.lambda[k] * w[k][i];
    }
    if (!is_zero(sum)) return "the sum of lambda w is not 0";
    std::vector<const ZVector<D>*> rows;
    for (std::size_t i = 0; i < D; ++i) {
      if (d.basis[i] >= w.size()) return "a basis position is out of range";
      if (i > 0 && d.basis[i] <= d.basis[i - 1]) return "the basis positions are not ascending";
      rows.push_back(&w[d.basis[i]]);
    }
    if (null_vector<D>(rows)) return "the basis wrenches are dependent";
    return std::nullopt;
  }
  if (is_zero(d.normal)) return "the normal is 0";
  for (std::size_t k = 0; k < w.size(); ++k)
    if (sgn(dot(d.normal, w[k])) < 0) return "v.w < 0 for wrench " + std::to_string(k);
  return std::nullopt;
}

// ---- the independent brute check (mpq_class elimination; shares nothing with the above) ----

namespace {
// Row-reduces the rows (each of length D) over Q; returns the rank and, if it is below D, in *null
// the kernel vector of the first column without a pivot.
template <int D>
std::size_t q_reduce(std::vector<QVector<D>> rows, QVector<D>* null) {
  std::size_t r = 0;
  std::vector<std::size_t> pivcol;
  for (std::size_t c = 0; c < D && r < rows.size(); ++c) {
    std::size_t p = r;
    while (p < rows.size() && sgn(rows[p][c]) == 0) ++p;
    if (p == rows.size()) continue;
    std::swap(rows[p], rows[r]);
    const Q inv = 1 / rows[r][c];
    for (auto& x : rows[r]) x *= inv;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i == r || sgn(rows[i][c]) == 0) continue;
      const Q f = rows[i][c];
      for (std::size_t j = 0; j < D; ++j) rows[i][j] -= f * rows[r][j];
    }
    pivcol.push_back(c);
    ++r;
  }
  if (null && r < D) {
    std::size_t f = 0;
    while (std::find(pivcol.begin(), pivcol.end(), f) != pivcol.end()) ++f;
    *null = QVector<D>{};
    (*null)[f] = 1;
    for (std::size_t i = 0; i < r; ++i) (*null)[pivcol[i]] = -rows[i][f];
  }
  return r;
}
}  // namespace

template <int D>
bool brute_positively_spans(std::span<const QVector<D>> w) {
  const std::size_t n = w.size();
  if (n < D + 1) return false;  // D+1 vectors at least positively span R^D
  if (q_reduce<D>(std::vector<QVector<D>>(w.begin(), w.end()), nullptr) < D) return false;
  // Every (D−1)-subset, by its index vector.
  std::vector<std::size_t> idx(D - 1);
  std::iota(idx.begin(), idx.end(), 0);
  while (true) {
    std::vector<QVector<D>> rows;
    for (auto k : idx) rows.push_back(w[k]);
    QVector<D> v;
    if (q_reduce<D>(rows, &v) == D - 1) {
      int pos = 0, neg = 0;
      for (const auto& x : w) {
        const int g = sgn(dot(v, x));
        pos += g > 0;
        neg += g < 0;
      }
      if (pos == 0 || neg == 0) return false;
    }
    std::size_t i = D - 1;
    while (i > 0 && idx[i - 1] == n - (D - 1) + (i - 1)) --i;
    if (i == 0) break;
    ++idx[i - 1];
    for (std::size_t j = i; j < D - 1; ++j) idx[j] = idx[j - 1] + 1;
  }
  return true;
}

bool cone_is_pointed(std::span<const Vec3> edges) {
  const std::size_t n = edges.size();
  std::vector<Q> A(4 * n), b{0, 0, 0, 1};
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < 3; ++i) A[i * n + k] = edges[k][i];
    A[3 * n + k] = 1;
  }
  detail::Phase1<Q, ExactSign> lp(A, b, 4, n, ExactSign{});
  lp.run(SIZE_MAX);
  return !lp.feasible();
}

#define EXACTGRASP_SPATIAL_INSTANTIATE(D)                                                              \
  template ZVector<D> primitive<D>(const QVector<D>&);                                                \
  template Scaled<D> scaled<D>(const ZVector<D>&);                                                    \
  template Decision<D> decide<D>(std::span<const ZVector<D>>, Method, std::span<const Scaled<D>>);    \
  template std::optional<std::string> check_decision<D>(const Decision<D>&, std::span<const ZVector<D>>); \
  template bool brute_positively_spans<D>(std::span<const QVector<D>>);
EXACTGRASP_SPATIAL_INSTANTIATE(2)
EXACTGRASP_SPATIAL_INSTANTIATE(3)
EXACTGRASP_SPATIAL_INSTANTIATE(6)
#undef EXACTGRASP_SPATIAL_INSTANTIATE

}  // namespace exactgrasp::spatial
