// The certificate checker: deliberately small and independent of the oracle.
//
// Trusting a verdict needs trusting only this file's .cpp (about 60 lines), the contact-set
// reader, the wrench formula w = (f_x, f_y, p_x f_y − p_y f_x) and GMP. It re-derives the
// grasp's boundary wrenches and checks, with exact rationals:
//   fc: true  — one λ > 0 per wrench, Σ λ·w = 0, and det of the three basis wrenches ≠ 0;
//   fc: false — v ≠ 0 and v·w ≥ 0 for every wrench.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "exactgrasp/exact/certificate.hpp"
#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp {

// "" if the certificate holds for this contact set; otherwise why it does not.
std::string check_certificate(const ContactSet& set, const Certificate& cert);

}  // namespace exactgrasp

namespace exactgrasp {

// What `check --complete` found (docs/formats.md "Proofs").
struct CompleteCheck {
  std::size_t certificates = 0, fails = 0;
  std::vector<std::string> failures;  // "fails line L: why", at most the first 100
  std::uint64_t grasps = 0, fc = 0, not_fc = 0;
  std::string incomplete;  // "" iff every grasp is proved exactly one way (and the list matches)
};

// The most contacts check_complete takes: the core's bound (proofcheck/check_core.c, n <= 2^20).
inline constexpr std::size_t kCompleteMaxContacts = std::size_t{1} << 20;

// The bytes of check_complete's table for n contacts (n < 2^21): one per grasp of `arity` (2 or 3)
// contacts and one more, C(n, arity) + 1. The core allocates it before any line is read.
std::uint64_t complete_check_bytes(std::size_t n, std::size_t arity);

// Checks a whole proof with the standalone checker's core (proofcheck/check_core.c, GMP only):
// every certificate, and that each grasp of `arity` contacts is proved FC or not FC exactly one
// way; given `list` (grasps with their 1-based lines), that it is exactly the proved-FC set.
// The JSON numbers are rescaled to the core's primitive integer wrenches (positive factors).
// More than kCompleteMaxContacts contacts, or a table that cannot be allocated, is an InputError
// naming the numbers (the command line refuses a set over its --max-memory while reading it).
CompleteCheck check_complete(const ContactSet& set, const std::vector<Certificate>& certs, std::size_t arity,
                             const std::vector<std::pair<Grasp, std::size_t>>* list);

}  // namespace exactgrasp
