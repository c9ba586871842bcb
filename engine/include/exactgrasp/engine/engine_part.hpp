// What every part of the engine (pairs.hpp, anchor_view.hpp, candidates.hpp, the case files)
// shares: the anchor, the wrench-to-contact map, the clock of the --stats times, one bitmap bit.
// Each part is a class template over the kernel deriving from EnginePart (an empty base: the
// helpers once, no state); engine.hpp composes them (docs/engine.md "Where things are").
#pragma once
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "exactgrasp/engine/expensive_checks.hpp"

namespace exactgrasp {

struct EnginePart {
  // The anchor contact i: S = −F_i, Π_i its plane, w_il and w_ir its boundary wrenches.
  struct Anchor {
    std::uint32_t i;
    bool frame;            // w_il, w_ir independent
    std::size_t il, ir;    // boundary wrench indices of the anchor
  };
  // The anchor i with its wrenches; `ray`: F_i is a ray (no frame).
  static Anchor anchor(std::uint32_t i, bool ray) { return {i, !ray, 2 * std::size_t{i}, 2 * std::size_t{i} + 1}; }

  using Clock = std::chrono::steady_clock;
  // Seconds since t0 (the --stats times).
  static double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }
  // The contact of wrench w (wrenches 2c and 2c + 1 bound F_c).
  static std::uint32_t contact(std::size_t w) { return static_cast<std::uint32_t>(w / 2); }
  // Bit k % 64 of a bitmap word.
  static std::uint64_t bit(std::uint32_t k) { return std::uint64_t{1} << (k % 64); }
};

}  // namespace exactgrasp
