// Human-readable explanation of one triple: which case condition of which anchor makes it force
// closure (or sits exactly on its boundary), with its witnessing wrenches, plus the oracle's
// verdict and certificate. Used by `exactgrasp explain` and by the verifier for one difference.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "exactgrasp/exact/conditions.hpp"
#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/exact/oracle.hpp"

namespace exactgrasp {

struct CaseExplanation {
  CaseKind kind{};
  Version version = Version::alpha;
  std::uint32_t anchor = 0;
  std::vector<std::uint32_t> wrenches;    // witnesses (meaning per kind: conditions.hpp)
  std::vector<std::string> wrench_names;  // "w_2l", …
  Grasp grasp;                            // the FC grasp the condition certifies when it holds
  bool holds = false;                     // geometric form (authoritative)
  bool seed_holds = false;                // corrected seed form (false without a frame)
  bool has_frame = true;
  bool on_boundary = false;  // fails only through an exact zero of a strict requirement
  std::string sentence;      // what the condition says here, in words
  std::vector<std::string> atoms;       // the sign facts (geometric form), names substituted
  std::vector<std::string> seed_notes;  // the class / α-β comparisons the seed form made
  std::vector<std::string> tight;       // the exact ties ("d[w_1l,w_1r,−w_0l] = 0", "α_p + α_q = π")
};

struct Explanation {
  Grasp triple;                        // sorted
  bool fc = false;                     // oracle verdict
  Certificate certificate;             // oracle certificate (certify)
  bool found = false;                  // some case condition certifies it (or a pair inside it)
  std::vector<CaseExplanation> holding;   // every case instance that holds
  std::vector<CaseExplanation> boundary;  // every case instance exactly on its boundary
  std::vector<std::string> reasons;       // one sentence per holding instance
  std::vector<std::string> degenerate;    // one line per boundary instance / exact tie
};

// Explains the triple {i, j, k} of `set` (indices distinct and in range; any order).
Explanation explain_triple(const ContactSet& set, std::uint32_t i, std::uint32_t j, std::uint32_t k);

// For a verifier's single difference: which case conditions of the triple sit exactly on their
// boundary, and which holding conditions rest on an exact equality ("−w_0l coincides with w_1r").
std::vector<std::string> boundary_notes(const ContactSet& set, std::uint32_t i, std::uint32_t j,
                                        std::uint32_t k);

std::string to_text(const Explanation& e);
nlohmann::json to_json(const Explanation& e);

// "w_3l" / "w_3r" for wrench index 2c / 2c + 1.
std::string wrench_name(std::uint32_t idx);

}  // namespace exactgrasp
