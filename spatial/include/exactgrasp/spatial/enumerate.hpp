// Every grasp of k fingers of a spatial set by brute force over the filtered exact test (the
// oracle of docs/spatial.md; the output-sensitive engine stays planar).
#pragma once
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "exactgrasp/spatial/contact.hpp"
#include "exactgrasp/spatial/force_closure.hpp"

namespace exactgrasp::spatial {

// Each contact's primitive generator wrenches ŵ (center 0, rho 1) and their scaled doubles.
struct PreparedSet {
  std::vector<std::vector<ZVector<6>>> wrenches;
  std::vector<std::vector<Scaled<6>>> scaled;
  std::size_t size() const { return wrenches.size(); }
};
PreparedSet prepare(const SpatialSet& set);

// The grasp's wrenches, contact after contact (certificate order), and its decision.
std::vector<ZVector<6>> grasp_primitive_wrenches(const PreparedSet& set, std::span<const std::uint32_t> grasp);
Decision<6> decide_grasp(const PreparedSet& set, std::span<const std::uint32_t> grasp,
                         Method method = Method::filtered);

// Calls visit(grasp, decision) for every grasp of `fingers` distinct contacts (ascending indices),
// in lexicographic order. `threads` > 1 decides in parallel (the calls stay in order).
void for_each_grasp(const PreparedSet& set, std::size_t fingers,
                    const std::function<void(std::span<const std::uint32_t>, const Decision<6>&)>& visit,
                    unsigned threads = 1, Method method = Method::filtered);

// The number of grasps of `fingers` contacts out of n (C(n, fingers)); SIZE_MAX on overflow.
std::uint64_t grasp_count(std::uint64_t n, std::size_t fingers);

}  // namespace exactgrasp::spatial
