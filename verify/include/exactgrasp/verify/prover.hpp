// Fast certificates and complete proofs (docs/formats.md "Proofs").
//
// The prover decides with the filtered exact signs of a WrenchTable and then does one exact
// integer solve (FC) or one exact cross product (not FC) per grasp, on the primitive integer
// wrenches ŵ (the coprime integer vector positively proportional to each boundary wrench).
// Nothing it writes is trusted: every line is re-checked by the checker (proofcheck/).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <gmpxx.h>

#include "exactgrasp/exact/certificate.hpp"
#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/exact/grasp_prover.hpp"
#include "exactgrasp/exact/triple_sink.hpp"
#include "exactgrasp/exact/wrench_table.hpp"

namespace exactgrasp {

// One line of a proof (ProofLine, in numbers of the primitive integer wrenches): exact/grasp_prover.hpp.

struct ProofStats {
  std::uint64_t grasps = 0;       // grasps of the arity (complete proofs) or certified
  std::uint64_t fc = 0;           // FC lines
  std::uint64_t not_fc = 0;       // not-FC grasps
  std::uint64_t cover_lines = 0;  // cover and per-grasp not-FC lines written
  std::uint64_t slow = 0;         // grasps that needed the exact construction (certify_wrenches)
};

// How many lines of a proof prove each not-FC grasp of `arity` contacts of n (a count per grasp,
// saturating: a saturated count is never lowered), and the prune of complete proofs.
class CoverCounts {
 public:
  CoverCounts(std::uint32_t n, std::size_t arity);
  bool proved(const std::uint32_t* grasp) const;  // some line marked so far proves it
  // Adds (delta 1) or removes (-1) a not_fc line's grasp or every grasp of a cover's contacts.
  void mark(const ProofLine& l, int delta);
  // Last first, drops each line (marked before) every grasp of which another kept line also
  // proves: every kept line then proves a grasp no other line proves. Returns keep flags.
  std::vector<char> prune(const std::vector<ProofLine>& lines);

 private:
  static constexpr std::uint16_t kSat = 0xffff;
  std::size_t arity_;
  std::vector<std::uint16_t> count_;
};

class Prover {
 public:
  explicit Prover(const ContactSet& set);
  std::size_t contacts() const { return table_.contacts(); }

  // The certificate of one grasp (distinct indices, in the order given): GraspProver's.
  void prove(std::span<const std::uint32_t> grasp, ProofLine& out);
  // Every grasp of `arity` contacts in lexicographic order, one line each, written as it goes.
  void prove_all(std::size_t arity, const std::function<void(const ProofLine&)>& out);
  // A complete proof of the grasps of `arity` contacts: one fc line per FC grasp (written as it
  // goes), then a greedy cover of every other grasp by planes, pruned so that every cover proves
  // some grasp no other line proves. With `anchors` (certify --shard): the part of such a proof
  // for the grasps whose smallest index is in the range; merge_complete_parts joins the parts.
  void prove_complete(std::size_t arity, const std::function<void(const ProofLine&)>& out,
                      AnchorRange anchors = {0, ~std::uint32_t{0}});

  // The JSON line (docs/formats.md), λ rescaled to the wrenches as read.
  std::string json_line(const ProofLine& l) const;
  // The canonical text line (docs/formats.md "Proofs: the canonical text form").
  static std::string canonical_line(const ProofLine& l);
  // The canonical header line "p ARITY N".
  std::string canonical_header(std::size_t arity) const;
  // The canonical contact set: one "x y lx ly rx ry" line per contact (left edge first).
  static std::string canonical_contacts(const ContactSet& set);

  ProofStats stats;

 private:
  // The contacts whose two wrenches satisfy s·det[ŵ_a, ŵ_b, ŵ] ≥ 0.
  void support(std::uint32_t a, std::uint32_t b, int sign, std::vector<std::uint32_t>& out) const;

  WrenchTable table_;
  GraspProver core_;  // each grasp's certificate (exact/grasp_prover.hpp)
};

// One line of a part of a sharded complete proof (certify --complete --shard K/N), as the merge
// sees it: its kind, its grasp or cover contacts (ascending), and its text, kept verbatim.
struct ProofPartLine {
  ProofLine::Kind kind = ProofLine::fc;
  std::vector<std::uint32_t> contacts;
  std::string text;
};

// The lines of one complete proof made of the parts' lines (certify --merge): every fc line, in
// the order given, then the not-FC lines and covers that CoverCounts::prune keeps over all parts,
// in the order given. Nothing is trusted: the merged proof is re-checked by check --complete.
std::vector<const ProofPartLine*> merge_complete_parts(std::uint32_t n, std::size_t arity,
                                                       const std::vector<ProofPartLine>& lines);

}  // namespace exactgrasp
