// The seed's classes of a wrench in an anchor frame (theory.md §4, docs/theory.md §3): the side
// of its dual point with respect to the f'_y axis, its dual sign, and whether it lies at A or B.
// Computed by the frame kernels (sign_kernel.hpp: FrameKernel), read by the seed's rows.
#pragma once
#include <cstdint>
#include <string>

namespace exactgrasp {

// Side of the dual point Ω(r') with respect to the f'_y axis.
enum class Side : std::int8_t { L = -1, M = 0, R = 1 };

// The seed's nine classes V_side^sign, plus the two degenerate positions the α / β angle is
// undefined at (dual point exactly at A or at B, with either sign).
struct PointClass {
  Side side = Side::M;
  int sign = 0;          // sign of τ': +1 positive dual point, 0 point at infinity, −1 negative
  bool on_A = false;     // d_A(r) = 0: r ∈ R·a (dual point at A); α undefined
  bool on_B = false;     // d_B(r) = 0: r ∈ R·b (dual point at B); β undefined
  // r is a positive multiple of a = −w_il ("coincides with A") / of b = −w_ir.
  bool at_A() const { return on_A && sign > 0; }
  bool at_B() const { return on_B && sign > 0; }
  bool is(Side s, int sg) const { return side == s && sign == sg; }
  // V_side^+ ∪ V_side^0 (positive or at infinity).
  bool pos_or_inf(Side s) const { return side == s && sign >= 0; }
  friend bool operator==(const PointClass&, const PointClass&) = default;
};

// "V_L^+", "V_M^0", … (with " at A" / " at B" appended when on_A / on_B).
inline std::string to_text(const PointClass& c) {
  std::string s = "V_";
  s += c.side == Side::L ? "L" : (c.side == Side::R ? "R" : "M");
  s += c.sign > 0 ? "^+" : (c.sign < 0 ? "^-" : "^0");
  if (c.on_A) s += " at A";
  if (c.on_B) s += " at B";
  return s;
}

}  // namespace exactgrasp
