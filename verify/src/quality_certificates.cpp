// Checking quality certificates through proofcheck/quality_core.c (see quality_certificates.hpp).
#include "exactgrasp/verify/quality_certificates.hpp"

#include <cstdlib>
#include <new>

#include "quality_core.h"
#include "exactgrasp/exact/error.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/checker.hpp"

namespace exactgrasp {

namespace {

// The core's checker for the set and the user's parameters, freed with it.
struct Core {
  egq* q = nullptr;
  Core(const ContactSet& set, std::size_t arity, const QualityParams& p, EpsClaim claim, const Q& value) {
    const Q one = 1;
    q = egq_new(set.size(), static_cast<unsigned>(arity), p.metric == QualityMetric::L1 ? EGQ_L1 : EGQ_LINF,
                p.normalisation == ForceNormalisation::None       ? EGQ_NONE
                : p.normalisation == ForceNormalisation::UnitEdge ? EGQ_EDGE
                                                                  : EGQ_NORMAL,
                p.center.x.get_mpq_t(), p.center.y.get_mpq_t(), p.max_radius ? one.get_mpq_t() : p.torque_scale.get_mpq_t(),
                p.max_radius, claim == EpsClaim::Equal ? EGQ_EQUAL : claim == EpsClaim::AtLeast ? EGQ_AT_LEAST : EGQ_AT_MOST,
                value.get_mpq_t());
    if (!q) throw std::bad_alloc();
    for (std::size_t i = 0; i < set.size(); ++i) {
      const Contact& c = set.contacts[i];
      const Q six[6] = {c.p.x, c.p.y, c.left.x, c.left.y, c.right.x, c.right.y};
      mpq_t raw[6];
      for (int k = 0; k < 6; ++k) *raw[k] = *six[k].get_mpq_t();  // shallow views, read only
      egq_contact(q, i, raw[0]);
    }
  }
  ~Core() { egq_free(q); }
  Core(const Core&) = delete;
  Core& operator=(const Core&) = delete;
};

// A malloc'd C string as a std::string, freed.
std::string owned(char* s) {
  std::string out(s ? s : "");
  std::free(s);
  return out;
}

}  // namespace

QualityCertificateCheck check_quality_certificates(const ContactSet& set, std::size_t arity, const QualityParams& params,
                                                   EpsClaim claim, const Q& value, const std::string& text,
                                                   const std::string& path, const std::string& contacts_path) {
  Core core(set, arity, params, claim, value);
  if (const char* why = egq_ready(core.q)) throw InputError(Where{contacts_path, 0, 0, "--torque-scale"}, why);
  QualityCertificateCheck r;
  r.expected_header = owned(egq_header(core.q));
  r.about = owned(egq_claim_text(core.q)) + " of " + claim_text(set, arity);
  std::size_t line_no = 0;
  for (std::size_t s = 0; s < text.size();) {
    const std::size_t e = text.find('\n', s);
    ++line_no;
    const Where at{path, line_no, 1, ""};
    if (e == std::string::npos) throw InputError(at, "the last line has no newline");
    std::string line = text.substr(s, e - s);
    s = e + 1;
    if (line.find('\0') != std::string::npos) throw InputError(at, "NUL byte");
    if (line_no == 1) {
      if (line.rfind("q ", 0) != 0)
        throw InputError(at, "expected 'q ARITY N METRIC CX CY RHO NORM' (a quality certificate: certify --quality)");
      const std::string n = " " + std::to_string(set.size()) + " ";
      if (line.rfind("q 2" + n, 0) != 0 && line.rfind("q 3" + n, 0) != 0)
        throw InputError(at, "the header '" + quote_excerpt(line, 64) + "' does not state arity 2 or 3 and " +
                                 std::to_string(set.size()) + " contacts (the number in CONTACTS)");
      r.header = line;
      if (line != r.expected_header) {
        r.refused = true;
        return r;
      }
      continue;
    }
    if (line.rfind("e ", 0) != 0) throw InputError(at, "expected a line of kind e");
    ++r.lines;
    const char* why = nullptr;
    const int v = egq_line(core.q, line.data() + 2, &why);
    if (v == EGQ_MALFORMED || v == EGQ_UNUSABLE) throw InputError(at, why);
    if (v == EGQ_FAILS && ++r.fails <= 100) r.failures.emplace_back(line_no, why);
  }
  if (line_no == 0) throw InputError(Where{path, 1, 1, ""}, "expected 'q ARITY N METRIC CX CY RHO NORM'");
  return r;
}

}  // namespace exactgrasp
