#include "exactgrasp/fast/double_range.hpp"

#include "exactgrasp/exact/rational.hpp"

namespace exactgrasp::fast {

std::optional<DoubleRangeProblem> double_range_problem(const ContactSet& set) {
  mpz_class big;
  mpz_ui_pow_ui(big.get_mpz_t(), 2, kDoubleRangeExponent);
  const Q hi(big), lo(mpz_class(1), big);
  const auto ws = boundary_wrenches(set);
  for (std::size_t a = 0; a < ws.size(); ++a) {
    const char* names[3] = {"force x", "force y", "torque"};
    const Q* comps[3] = {&ws[a].x, &ws[a].y, &ws[a].t};
    for (int k = 0; k < 3; ++k) {
      const Q m = abs(*comps[k]);
      if (sgn(m) == 0 || (m >= lo && m <= hi)) continue;
      DoubleRangeProblem p;
      p.contact = a / 2;
      if (p.contact < set.size()) p.where = set.contacts[p.contact].where;
      p.message = "contact " + std::to_string(p.contact) + ": a boundary wrench's " + names[k] + " component (about " +
                  to_decimal(*comps[k], 6) + ") is " + (m > hi ? "too large" : "too small") +
                  " for the double engines (they need every nonzero component within 2^-340 .. 2^340, about "
                  "1e-102 .. 1e102, so that no determinant overflows or underflows); use --engine exact";
      return p;
    }
  }
  return std::nullopt;
}

void require_double_range(const ContactSet& set) {
  if (const auto problem = double_range_problem(set)) throw InputError(problem->where, problem->message);
}

}  // namespace exactgrasp::fast
