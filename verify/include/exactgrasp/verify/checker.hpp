// The certificate checker: deliberately small and independent of the oracle.
//
// Trusting a verdict needs trusting only this file's .cpp (about 60 lines), the contact-set
// reader, the wrench formula w = (f_x, f_y, p_x f_y − p_y f_x) and GMP. It re-derives the
// grasp's boundary wrenches and checks, with exact rationals:
//   fc: true  — one λ > 0 per wrench, Σ λ·w = 0, and det of the three basis wrenches ≠ 0;
//   fc: false — v ≠ 0 and v·w ≥ 0 for every wrench.
#pragma once
#include <string>

#include "exactgrasp/exact/certificate.hpp"
#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp {

// "" if the certificate holds for this contact set; otherwise why it does not.
std::string check_certificate(const ContactSet& set, const Certificate& cert);

}  // namespace exactgrasp
