// Exact rationals: the one number type every decision in exact/ and verify/ uses.
#pragma once
#include <gmpxx.h>
#include <string>

namespace exactgrasp {

using Q = mpq_class;  // always kept canonical (numerator/denominator coprime, denominator > 0)

// Sign of an exact rational: -1, 0 or +1.
inline int sign(const Q& q) { return sgn(q); }

// Canonical text: "n" for integers, "n/d" otherwise (formats.md accepts both).
inline std::string to_text(const Q& q) { return q.get_str(); }

}  // namespace exactgrasp

namespace exactgrasp {
// A short decimal rendering of q (e.g. "1.2346e-26"), for people: never used to decide anything.
std::string to_decimal(const Q& q, int digits = 5);

// The binary64 value nearest to q (ties to even, subnormals included: IEEE round-to-nearest), as
// an exact rational; *overflow is set (and 0 returned) if q rounds beyond the largest double.
Q nearest_double(const Q& q, bool* overflow);
}  // namespace exactgrasp
