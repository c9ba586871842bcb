// The certificate checkers. Every verdict of `exactgrasp check` (with and without --complete) and
// of the library's check() comes from the standalone checker's core, proofcheck/check_core.c (C
// and GMP only): trusting it needs trusting check_core.c, the contact-set reader and GMP.
// check_certificate below is a second, independent checker in C++ rationals, kept as a
// differential test of the core (tests/test_checker.cpp, the libFuzzer proofs harness). It
// re-derives the grasp's boundary wrenches and checks, with exact rationals:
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
  // The covers' marking work: grasps proved by a cover for the first time, and again (only covers
  // that each prove a new grasp are marked: a repeated or later cover is refused on sight).
  unsigned long long covered_fresh = 0, covered_again = 0;
};

// The most contacts check_complete takes: the core's bound (proofcheck/check_core.c, n <= 2^20).
inline constexpr std::size_t kCompleteMaxContacts = std::size_t{1} << 20;

// The bytes of check_complete's table for n contacts (n < 2^21): one per grasp of `arity` (2 or 3)
// contacts and one more, C(n, arity) + 1. The core allocates it before any line is read.
std::uint64_t complete_check_bytes(std::size_t n, std::size_t arity);

// Every certificate through the core (not complete mode): "" for each that holds, else why not.
// `arity` is what the user claims (2 or 3): a grasp of another size fails, a cover of fewer
// contacts proves nothing and fails.
std::vector<std::string> check_certificates(const ContactSet& set, const std::vector<Certificate>& certs,
                                            std::size_t arity);

// The SHA-256 of the set's canonical contact text (Prover::canonical_contacts, what
// `certify --contacts-out` writes and exactgrasp-check reads): `sha256sum` of that file.
std::string contacts_sha256(const ContactSet& set);
// The SHA-256 of `text` in lowercase hex (proofcheck's sha256.c, as exactgrasp-check computes it).
std::string sha256_hex(const std::string& text);
// What a verdict is about: "triples of N contacts, sha256 HEX" (arity 2: "pairs").
std::string claim_text(const ContactSet& set, std::size_t arity);

// Checks a whole proof with the standalone checker's core (proofcheck/check_core.c, GMP only):
// every certificate, and that each grasp of `arity` contacts is proved FC or not FC exactly one
// way; given `list` (grasps with their 1-based lines), that it is exactly the proved-FC set.
// The JSON numbers are rescaled to the core's primitive integer wrenches (positive factors).
// More than kCompleteMaxContacts contacts, or a table that cannot be allocated, is an InputError
// naming the numbers (the command line refuses a set over its --max-memory while reading it).
CompleteCheck check_complete(const ContactSet& set, const std::vector<Certificate>& certs, std::size_t arity,
                             const std::vector<std::pair<Grasp, std::size_t>>* list);

}  // namespace exactgrasp
