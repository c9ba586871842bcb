// The diff of a reported grasp set against the exact truth, with an explanation per difference.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "exactgrasp/exact/certificate.hpp"
#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp {

struct ReportedGrasp {
  Grasp grasp;          // sorted contact indices
  std::size_t line = 0; // where the report listed it
};

struct Difference {
  Grasp grasp;
  bool missing = false;              // FC but not reported (else: reported but not FC)
  std::vector<std::string> reasons;  // one sentence per line
};

struct VerifyReport {
  std::size_t missing = 0, extra = 0, agree = 0;
  std::vector<Difference> differences;  // sorted by grasp
  struct Duplicate {
    Grasp grasp;
    std::vector<std::size_t> lines;
  };
  std::vector<Duplicate> duplicates;
};

// Compares `reported` (grasps of `arity` contacts: 3, or 2 for pairs) with the exact FC set.
VerifyReport verify_grasps(const ContactSet& set, const std::vector<ReportedGrasp>& reported,
                           std::size_t arity);

// Why a grasp that is not FC is not: its separating plane and the wrenches lying on it.
std::vector<std::string> explain_not_fc(const ContactSet& set, const Grasp& grasp);
// How robustly an FC grasp is FC: the smallest positive margin over the planes of wrench pairs.
std::vector<std::string> explain_fc(const ContactSet& set, const Grasp& grasp);

// Wrench names in the theory's notation: position 2k is w_{g_k l}, 2k+1 is w_{g_k r}.
std::string wrench_name(const Grasp& grasp, std::size_t position);

}  // namespace exactgrasp
