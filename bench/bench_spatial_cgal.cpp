// CGAL's exact LP solver (Quadratic_program over Gmpzf) against the spatial test on the same triples
// (docs/benchmarks.md "Spatial force closure"): the feasibility of sum λ_k ŵ_k = 0, λ_k >= 1, which
// with rank 6 is force closure. Measures only; the project's test is spatial::decide.
//   bench_spatial_cgal [N] [FAMILY]
#include <CGAL/Gmpz.h>
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "exactgrasp/fuzz/spatial_families.hpp"
#include "exactgrasp/spatial/enumerate.hpp"

using namespace exactgrasp;

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 30;
  const std::string family = argc > 2 ? argv[2] : "sphere";
  const fuzz::SpatialFamily* f = nullptr;
  for (const auto& x : fuzz::spatial_families())
    if (x.name == family) f = &x;
  if (!f) return 2;
  fuzz::Rng rng(1);
  auto set = fuzz::generate_spatial(*f, rng, n);
  for (auto& c : set.contacts) c.edges = spatial::pyramid_edges(c.normal, Q(1, 2), 4), c.gamma = 0;
  const auto prepared = spatial::prepare(set);
  std::uint64_t tests = 0, agree = 0, fc = 0;
  const std::clock_t c0 = std::clock();
  spatial::for_each_grasp(prepared, 3, [&](std::span<const std::uint32_t>, const spatial::Decision<6>& d) {
    // (the decision d is made by the filtered test; only CGAL's time is measured below)
    (void)d;
  });
  const double ours = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const std::clock_t c1 = std::clock();
  std::vector<std::uint32_t> g = {0, 1, 2};
  std::vector<bool> cgal_fc;
  while (true) {
    const auto w = spatial::grasp_primitive_wrenches(prepared, g);
    CGAL::Quadratic_program<CGAL::Gmpz> lp(CGAL::EQUAL, true, 1, false, 0);
    for (std::size_t k = 0; k < w.size(); ++k)
      for (int i = 0; i < 6; ++i) lp.set_a(static_cast<int>(k), i, CGAL::Gmpz(w[k][static_cast<std::size_t>(i)].get_mpz_t()));
    for (int i = 0; i < 6; ++i) lp.set_b(i, 0);
    const auto s = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
    cgal_fc.push_back(!s.is_infeasible());  // FC iff feasible and rank 6 (the rank is not checked here)
    ++tests;
    // next triple
    std::size_t i = 3;
    while (i > 0 && g[i - 1] == n - 3 + (i - 1)) --i;
    if (i == 0) break;
    ++g[i - 1];
    for (std::size_t j = i; j < 3; ++j) g[j] = g[j - 1] + 1;
  }
  const double cgal = static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
  std::size_t k = 0;
  std::uint64_t rank_deficient = 0;  // CGAL feasible, not FC: the wrenches have rank < 6
  spatial::for_each_grasp(prepared, 3, [&](std::span<const std::uint32_t> gr, const spatial::Decision<6>& d) {
    const bool same = d.fc == cgal_fc[k++];
    agree += same;
    fc += d.fc;
    if (!same && !d.fc) {  // v·ŵ = 0 for every wrench: rank < 6, which an LP feasibility alone misses
      bool all_zero = true;
      for (const auto& x : spatial::grasp_primitive_wrenches(prepared, gr)) all_zero = all_zero && sgn(spatial::dot(d.normal, x)) == 0;
      rank_deficient += all_zero;
    }
  });
  std::printf("n=%zu family=%s triples=%llu fc=%llu agree=%llu rank-deficient=%llu filtered=%.0f/cpu-s cgal-gmpzf=%.0f/cpu-s\n", n,
              family.c_str(), static_cast<unsigned long long>(tests), static_cast<unsigned long long>(fc),
              static_cast<unsigned long long>(agree), static_cast<unsigned long long>(rank_deficient),
              static_cast<double>(tests) / ours, static_cast<double>(tests) / cgal);
  return agree + rank_deficient == tests ? 0 : 1;
}
