// Whether a contact set lies within what the double engines can compute with (docs/fast.md,
// docs/reliability.md "The double engines").
//
// DoubleSigns rounds each boundary wrench component to binary64 and forms 3×3 determinants: sums
// of six products of three components. If every nonzero component c has 2^-kDoubleRangeExponent ≤
// |c| ≤ 2^kDoubleRangeExponent (kDoubleRangeExponent = 340), every product lies in [2^-1020, 2^1020]
// and the sum of six below 2^1023: no overflow, no underflow, no subnormal loss anywhere, so the
// double answer is an approximation with the relative error the tolerance is chosen for. Outside
// that range (e.g. coordinates of 1e400, which the exact reader accepts) the double answer can be
// garbage; `enumerate --engine fast|double-brute` refuses such input (exit 2) with this reason.
#pragma once
#include <optional>
#include <string>

#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/exact/error.hpp"

namespace exactgrasp::fast {

inline constexpr int kDoubleRangeExponent = 340;

struct DoubleRangeProblem {
  std::size_t contact = 0;  // index of the offending contact
  Where where;              // its position in the input (if read from a file)
  std::string message;      // what is out of range, and the bound
};

// The first contact whose wrench components leave the range above, if any.
std::optional<DoubleRangeProblem> double_range_problem(const ContactSet& set);

// InputError (at the offending contact, with the reason above) if the set leaves the range: every
// tolerant engine of the registry (fast/engines.hpp) calls it before it computes, so no caller
// (CLI, library, Python, fuzz, suite) gets a garbage answer or a crash from out-of-range doubles.
void require_double_range(const ContactSet& set);

}  // namespace exactgrasp::fast
