// A dense phase-1 simplex with Bland's rule, over any number type with a sign function: over
// mpq_class it decides (exact, terminates by Bland's rule), over double it only proposes.
#pragma once
#include <cstddef>
#include <vector>

namespace exactgrasp::spatial::detail {

// Finds x ≥ 0 with A x = b (A is m × n, row-major) or the Farkas certificate that none exists,
// by minimising the sum of m artificial variables. `sign(t)` is -1, 0 or +1.
template <class T, class Sign>
class Phase1 {
 public:
  Phase1(const std::vector<T>& A, const std::vector<T>& b, std::size_t m, std::size_t n, Sign sign)
      : m_(m), n_(n), w_(n + m + 1), t_((m + 1) * (n + m + 1)), basis_(m), flip_(m), sign_(sign) {
    for (std::size_t i = 0; i < m; ++i) {
      flip_[i] = sign_(b[i]) < 0 ? -1 : 1;
      for (std::size_t j = 0; j < n; ++j) at(i, j) = flip_[i] < 0 ? T(-A[i * n + j]) : A[i * n + j];
      at(i, n + i) = T(1);
      at(i, w_ - 1) = flip_[i] < 0 ? T(-b[i]) : b[i];
      basis_[i] = n + i;
      for (std::size_t j = 0; j < n; ++j) at(m, j) -= at(i, j);
      at(m, w_ - 1) -= at(i, w_ - 1);
    }
  }

  // Pivots until optimal (true) or `max_pivots` pivots were made (false).
  bool run(std::size_t max_pivots) {
    for (std::size_t it = 0; it < max_pivots; ++it) {
      std::size_t c = w_;
      for (std::size_t j = 0; j + 1 < w_; ++j)
        if (sign_(at(m_, j)) < 0) {
          c = j;
          break;
        }
      if (c == w_) return true;
      std::size_t r = m_;
      T best{};
      for (std::size_t i = 0; i < m_; ++i) {
        if (sign_(at(i, c)) <= 0) continue;
        T ratio = at(i, w_ - 1) / at(i, c);
        if (r == m_ || ratio < best || (!(best < ratio) && basis_[i] < basis_[r])) {
          r = i;
          best = ratio;
        }
      }
      if (r == m_) return true;  // unbounded cannot happen in phase 1 (the objective is >= 0)
      pivot(r, c);
    }
    return false;
  }

  // After run(): whether the artificial sum reached 0 (A x = b, x >= 0 is feasible).
  bool feasible() const { return sign_(at(m_, w_ - 1)) == 0; }
  // x_j (0 for nonbasic variables).
  std::vector<T> solution() const {
    std::vector<T> x(n_);
    for (std::size_t i = 0; i < m_; ++i)
      if (basis_[i] < n_) x[basis_[i]] = at(i, w_ - 1);
    return x;
  }
  // When infeasible: y with yᵀA >= 0 and yᵀb < 0 (from the optimal phase-1 duals).
  std::vector<T> farkas() const {
    std::vector<T> y(m_);
    for (std::size_t i = 0; i < m_; ++i) {
      y[i] = at(m_, n_ + i) - T(1);
      if (flip_[i] < 0) y[i] = -y[i];
    }
    return y;
  }
  const std::vector<std::size_t>& basis() const { return basis_; }
  // Pivots the artificial variables that stayed basic (at 0) out where some column allows it.
  void drive_out_artificials() {
    for (std::size_t i = 0; i < m_; ++i) {
      if (basis_[i] < n_) continue;
      for (std::size_t j = 0; j < n_; ++j)
        if (sign_(at(i, j)) != 0) {
          pivot(i, j);
          break;
        }
    }
  }

 private:
  T& at(std::size_t i, std::size_t j) { return t_[i * w_ + j]; }
  const T& at(std::size_t i, std::size_t j) const { return t_[i * w_ + j]; }

  void pivot(std::size_t r, std::size_t c) {
    const T p = at(r, c);
    for (std::size_t j = 0; j < w_; ++j) at(r, j) /= p;
    for (std::size_t i = 0; i <= m_; ++i) {
      if (i == r || sign_(at(i, c)) == 0) continue;
      const T f = at(i, c);
      for (std::size_t j = 0; j < w_; ++j) at(i, j) -= f * at(r, j);
    }
    basis_[r] = c;
  }

  std::size_t m_, n_, w_;
  std::vector<T> t_;
  std::vector<std::size_t> basis_;
  std::vector<int> flip_;
  Sign sign_;
};

}  // namespace exactgrasp::spatial::detail
