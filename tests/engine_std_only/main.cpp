// engine_std_only (tests/engine_std_only.cmake): the engine of engine/ instantiated with a kernel of
// 64-bit integers and built with engine/include alone (no GMP, CGAL, Eigen: the engine package
// stands on its own). On random contact sets with small integer positions and edges (coincident
// points, parallel edges, frictionless contacts: every degeneracy) its FC pairs and triples, in
// every Case (b) and (c) mode, must be the brute force's. Exit 0 and a summary line, or 1.
#include <array>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "exactgrasp/engine/brute_force.hpp"
#include "exactgrasp/engine/engine.hpp"

namespace {

using V3 = std::array<std::int64_t, 3>;
V3 cross(const V3& u, const V3& v) {
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}
std::int64_t dot(const V3& u, const V3& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
int sgn(std::int64_t x) { return (x > 0) - (x < 0); }

// Exact signs of small integer wrenches (no overflow: |w| <= 30, so every product here < 2^40).
struct IntKernel {
  static constexpr bool exact_signs = true;
  std::vector<V3> w;
  struct Pair {
    V3 c;
  };
  struct FrameRow {
    V3 n;
  };
  std::size_t contacts() const { return w.size() / 2; }
  Pair pair(std::size_t a, std::size_t b) const { return {cross(w[a], w[b])}; }
  int orient(const Pair& p, std::size_t, std::size_t, std::size_t c) const { return sgn(dot(p.c, w[c])); }
  int orient(std::size_t a, std::size_t b, std::size_t c) const { return orient(pair(a, b), a, b, c); }
  bool parallel(std::size_t a, std::size_t b) const { return cross(w[a], w[b]) == V3{0, 0, 0}; }
  int coef_sign(std::size_t r, std::size_t p, std::size_t q) const {
    return sgn(dot(cross(w[p], w[r]), cross(w[p], w[q])));
  }
  int dot_sign(std::size_t a, std::size_t b) const { return sgn(dot(w[a], w[b])); }
  // n = c × (b − a), a = −w_il, b = −w_ir, c = b × a (sign_kernel.hpp).
  FrameRow frame_row(std::size_t il, std::size_t ir) const {
    const V3 a{-w[il][0], -w[il][1], -w[il][2]}, b{-w[ir][0], -w[ir][1], -w[ir][2]};
    return {cross(cross(b, a), V3{b[0] - a[0], b[1] - a[1], b[2] - a[2]})};
  }
  int frame_sign(const FrameRow& f, std::size_t r) const { return sgn(dot(f.n, w[r])); }
};
static_assert(exactgrasp::EngineKernel<IntKernel>);

// splitmix64: the same sets on every machine.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
  }
  std::int64_t between(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
};

// A contact at (x, y) with edges left, right: right → left counter-clockwise spans [0, π).
bool valid_edges(std::int64_t lx, std::int64_t ly, std::int64_t rx, std::int64_t ry) {
  if ((lx == 0 && ly == 0) || (rx == 0 && ry == 0)) return false;
  const std::int64_t c = rx * ly - ry * lx;
  return c > 0 || (c == 0 && rx * lx + ry * ly > 0);
}

using Triples = std::vector<std::array<std::uint32_t, 3>>;

}  // namespace

int main() {
  using namespace exactgrasp;
  Rng rng{20};
  std::uint64_t sets = 0, triples = 0, pairs = 0;
  for (int run = 0; run < 2000; ++run) {
    IntKernel k;
    const auto n = static_cast<int>(rng.between(3, 9));
    while (static_cast<int>(k.contacts()) < n) {
      const std::int64_t x = rng.between(-4, 4), y = rng.between(-4, 4);
      const std::int64_t lx = rng.between(-3, 3), ly = rng.between(-3, 3);
      std::int64_t rx = rng.between(-3, 3), ry = rng.between(-3, 3);
      if (rng.between(0, 5) == 0) rx = lx, ry = ly;  // frictionless
      if (!valid_edges(lx, ly, rx, ry)) continue;
      k.w.push_back({lx, ly, x * ly - y * lx});
      k.w.push_back({rx, ry, x * ry - y * rx});
    }
    Triples brute;
    brute_fc_triples(k, [&](std::uint32_t i, std::uint32_t j, std::uint32_t l) { brute.push_back({i, j, l}); });
    const auto brute_pairs = brute_fc_pairs(k);
    for (CaseBMode b : {CaseBMode::rows, CaseBMode::wholesale})
      for (CSweepMode c : {CSweepMode::adaptive, CSweepMode::scan, CSweepMode::tree}) {
        Engine<IntKernel> e(k, b);
        e.set_c_sweep(c);
        Triples got;
        e.fc_triples([&](std::uint32_t i, std::uint32_t j, std::uint32_t l) { got.push_back({i, j, l}); });
        if (got != brute || e.fc_pairs() != brute_pairs) {
          std::printf("set %d (n = %d): the engine (case b %d, c sweep %d) found %zu triples, %zu pairs; the brute force %zu, %zu\n",
                      run, n, static_cast<int>(b), static_cast<int>(c), got.size(), e.fc_pairs().size(), brute.size(),
                      brute_pairs.size());
          return 1;
        }
      }
    ++sets;
    triples += brute.size();
    pairs += brute_pairs.size();
  }
  if (triples == 0 || pairs == 0) {
    std::printf("no FC triple or pair in %llu sets: the comparison is vacuous\n", static_cast<unsigned long long>(sets));
    return 1;
  }
  std::printf("the integer-kernel engine = the brute force on %llu sets (%llu FC triples, %llu FC pairs)\n",
              static_cast<unsigned long long>(sets), static_cast<unsigned long long>(triples),
              static_cast<unsigned long long>(pairs));
  return 0;
}
