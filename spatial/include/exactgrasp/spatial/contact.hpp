// The spatial contact model (docs/spatial.md): a point contact in R^3 with a polyhedral friction
// cone (explicit edges, or the rational pyramid inscribed in the circular cone of normal n and
// friction coefficient mu), optionally a soft finger (torsional coefficient gamma), and its
// generator wrenches in R^6.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "exactgrasp/exact/error.hpp"
#include "exactgrasp/spatial/vec.hpp"

namespace exactgrasp::spatial {

// The pyramid's edge count when a contact gives n and mu but no edges_count.
inline constexpr int kDefaultEdges = 4;
// The accepted edge counts: kMinEdges ... kMaxEdges.
inline constexpr int kMinEdges = 3;
inline constexpr int kMaxEdges = 64;

struct SpatialContact {
  Vec3 p;
  std::vector<Vec3> edges;  // the cone's generators, nonzero, the cone pointed (frictionless: one)
  Vec3 normal{};            // the inward normal; zero only for explicit edges given without "n"
  Q gamma = 0;              // torsional friction coefficient (soft finger); 0: a hard finger
  std::string id;           // optional user label
  Where where;              // where in the input it was defined
};

struct SpatialSet {
  std::vector<SpatialContact> contacts;
  std::string source;
  std::size_t size() const { return contacts.size(); }
};

// The rational pyramid of normal n ≠ 0, friction coefficient mu ≥ 0 and m edges (kMinEdges ≤ m ≤
// kMaxEdges): e_j = n + mu (c_j u + s_j v), with u = n × a (a the coordinate axis of smallest |n_a|,
// the first on ties), v = (n × u) / |n|_1, and (c_j, s_j) rational points on the unit circle at
// the angles 2πj/m (docs/spatial.md: exact for j·4/m integer, else the Pythagorean point of
// t = tan(πj/m) rounded to a multiple of 2^-16). u ⊥ v ⊥ n and |u|, |v| ≤ |n|, so every edge lies
// in the circular cone |f_t| ≤ mu f_n: the pyramid is inscribed (its FC implies the circular
// cone's), and it touches the circle for axis-aligned normals. mu = 0: the one edge n.
std::vector<Vec3> pyramid_edges(const Vec3& n, const Q& mu, int m);

// The unit-circle point (c, s) used for edge j of m (exact rationals, c² + s² = 1).
std::pair<Q, Q> circle_point(int j, int m);

// The number of generator wrenches of a contact: its edges, twice over for a soft finger.
inline std::size_t generator_count(const SpatialContact& c) {
  return c.edges.size() * (sgn(c.gamma) > 0 ? 2 : 1);
}

// The contact's generator wrenches, in order: for each edge e_j, w = (e_j, ((p − center) × e_j)/rho)
// for a hard finger; for a soft finger the two (e_j, ((p − center) × e_j ± gamma·proj_n(e_j))/rho),
// + first, where proj_n(e) = (e·n / n·n) n is the edge's normal part (the linearised soft-finger
// model: torsion about n at most gamma times the normal force). rho > 0. Force closure does not
// depend on center or rho (docs/spatial.md).
std::vector<Wrench6> contact_wrenches(const SpatialContact& c, const Vec3& center = {}, const Q& rho = 1);

// The wrenches of a grasp (contact indices), contact after contact in contact_wrenches' order.
std::vector<Wrench6> grasp_wrenches(const SpatialSet& set, std::span<const std::uint32_t> grasp,
                                    const Vec3& center = {}, const Q& rho = 1);

}  // namespace exactgrasp::spatial
