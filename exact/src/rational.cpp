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

}  // namespace exactgrasp
