// The floating-point filter's constants, each named once; docs/filter.md derives every one
// ("The constants"). A filter decides a sign only beyond its bound; within it, exact GMP decides.
#pragma once
#include <cstddef>

namespace exactgrasp::filter {

// u: the unit roundoff of IEEE binary64 with round-to-nearest.
inline constexpr double kUnit = 0x1p-53;
// A filterable integer component has at most this many bits: every product of three of them
// stays below 2^600, far from overflow, and (integers) never underflows.
inline constexpr std::size_t kMaxBits = 200;
// orient, per determinant: |fl(det) − det| < 12u·P̃ ≤ kOrientErr·P̃ (P̃ the computed permanent).
inline constexpr double kOrientErr = 16 * kUnit;
// orient, static stage: the table-wide bound is kOrientErr·fl(6·X·Y·T)·kStaticSlack, the slack
// covering the roundings of fl(6·X·Y·T) and of the scaling.
inline constexpr double kStaticSlack = 1 + 0x1p-50;
// parallel, per cross-product component: |fl(ab − cd) − (ab − cd)| < 7u(|ã||b̃| + |c̃||d̃|)
// ≤ kCrossErr·(…) for truncated integer components.
inline constexpr double kCrossErr = 8 * kUnit;
// frame_sign: |fl(d·ṽ) − n·v| < 8u·s (s the computed Σ|d_k||ṽ_k|); the bound used is 2^10 times
// that, kFrameErr·s, decided only for s in (kFrameMin, kFrameMax): below, s = 0 (a zero row or
// wrench); above, a product could overflow.
inline constexpr double kFrameErr = 0x1p-40;
inline constexpr double kFrameMin = 0x1p-600;
inline constexpr double kFrameMax = 0x1p+1000;

}  // namespace exactgrasp::filter
