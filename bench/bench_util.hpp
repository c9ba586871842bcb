// Shared by the benchmark programs.
#pragma once
#include <chrono>

namespace exactgrasp::bench {

// Wall-clock seconds taken by f().
template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace exactgrasp::bench
