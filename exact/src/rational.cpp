#include "exactgrasp/exact/rational.hpp"

#include <mpfr.h>

namespace exactgrasp {

std::string to_decimal(const Q& q, int digits) {
  mpfr_t f;
  mpfr_init2(f, 128);
  mpfr_set_q(f, q.get_mpq_t(), MPFR_RNDN);
  char buf[128];
  mpfr_snprintf(buf, sizeof buf, "%.*Rg", digits, f);
  mpfr_clear(f);
  return buf;
}

Q nearest_double(const Q& q, bool* overflow) {
  // MPFR's recipe for emulating IEEE binary64: 53 bits, the double exponent range, subnormalize.
  const mpfr_exp_t emin = mpfr_get_emin(), emax = mpfr_get_emax();
  mpfr_set_emin(-1073);
  mpfr_set_emax(1024);
  mpfr_t f;
  mpfr_init2(f, 53);
  int t = mpfr_set_q(f, q.get_mpq_t(), MPFR_RNDN);
  t = mpfr_check_range(f, t, MPFR_RNDN);
  mpfr_subnormalize(f, t, MPFR_RNDN);
  const bool inf = mpfr_inf_p(f) != 0;
  Q out;
  if (!inf) mpfr_get_q(out.get_mpq_t(), f);
  mpfr_clear(f);
  mpfr_set_emin(emin);
  mpfr_set_emax(emax);
  if (overflow) *overflow = inf;
  return out;
}

}  // namespace exactgrasp
