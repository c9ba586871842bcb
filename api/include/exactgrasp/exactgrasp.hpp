// exactgrasp as a library: the few calls a user needs, in one header (docs/library.md).
//
//   #include <exactgrasp/exactgrasp.hpp>
//   using namespace exactgrasp;
//   ContactSet set = contact_set({contact(0, 0, 1, 0, "1/2"), contact(2, 0, -1, 0, "1/2"), ...});
//   for (auto [i, j, k] : fc_triples(set)) ...          // every force-closure triple, exactly
//   bool fc = is_force_closure(set, {0, 1, 2});
//   VerifyResult r = verify(set, their_triples);       // another planner's list against the truth
//
// Every decision is exact (rationals, filtered signs with an exact fallback). Bad input — a zero
// normal, a negative μ, an index out of range, text that is not a number — throws InputError
// (exact/error.hpp) with the message the command line prints. This header includes only what
// its declarations need (no Eigen, no engine internals); the internals — WrenchTable, Engine<K>,
// the kernels, Verification's steps — are in the headers of their libraries, included directly
// (docs/library.md).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "exactgrasp/exact/certificate.hpp"   // Certificate, Grasp, Wrench
#include "exactgrasp/exact/contact.hpp"       // Contact, ContactSet, Vec2
#include "exactgrasp/exact/error.hpp"         // InputError, Where
#include "exactgrasp/exact/rational.hpp"      // Q
#include "exactgrasp/exact/reader.hpp"        // read_contact_file, the API's file reader
#include "exactgrasp/fast/engines.hpp"        // EngineKind, the engine registry (EngineStats declared)
#include "exactgrasp/fuzz/generators.hpp"     // fuzz::Generated, fuzz::GenOptions
#include "exactgrasp/verify/certificate_io.hpp"  // certificate_json_line (docs/library.md)
#include "exactgrasp/verify/report_reader.hpp"  // ReportFormat
#include "exactgrasp/verify/report_writer.hpp"  // ReasonSummary
#include "exactgrasp/verify/verify.hpp"       // MarginTolerance, GraspExplanation, VerifyCounts, Verification

namespace exactgrasp {

// ---- Numbers and contact sets ---------------------------------------------------------------

// An exact rational from whatever the caller has: an integer, a string of the file grammar
// ("0.1" is 1/10, "7/3", "1.5e-3"; parse_rational), an mpq_class, or a double taken at its exact
// binary value (Number(0.1) is 3602879701896397/36028797018963968, not 1/10: write "0.1" for the
// decimal). A NaN or infinite double, or text that is not a number, throws InputError.
class Number {
 public:
  Number(int v) : q_(v) {}
  Number(long v) : q_(v) {}
  Number(long long v);
  Number(unsigned v) : q_(v) {}
  Number(unsigned long v) : q_(v) {}
  Number(unsigned long long v);
  Number(double v);
  Number(const char* text) : Number(std::string_view(text)) {}
  Number(const std::string& text) : Number(std::string_view(text)) {}
  Number(std::string_view text);
  Number(Q q) : q_(std::move(q)) { q_.canonicalize(); }  // mpq_class(2, 6) is not canonical by itself
  const Q& value() const { return q_; }
  operator const Q&() const { return q_; }

 private:
  Q q_;
};

// A contact at (x, y) with inward normal (nx, ny) ≠ 0 and friction coefficient μ ≥ 0 (the cone
// edges n ± μ n⊥), or with explicit cone edges left/right (relabelled if given the other way
// round, as the readers do). The checks and messages are the readers'; `where` names the
// contact in messages (a default one says "<code>").
Contact contact(Number x, Number y, Number nx, Number ny, Number mu, std::string id = {});
Contact contact_edges(Number x, Number y, Number lx, Number ly, Number rx, Number ry, std::string id = {});
Contact contact(const Vec2& p, const Vec2& normal, const Q& mu, const Where& where, std::string id = {});
Contact contact_edges(const Vec2& p, Vec2 left, Vec2 right, const Where& where, std::string id = {});

// The contacts as a set; two contacts with one (nonempty) id are an InputError, as in a file
// (check_unique_ids, exact/reader.hpp).
ContactSet contact_set(std::vector<Contact> contacts, std::string source = "<code>");
// A contact file of any format the command line reads: read_contact_file (exact/reader.hpp).

// The contact set as plain text, one "x y lx ly rx ry" line per contact (exact; readable again).
std::string to_text(const ContactSet& set);

// ---- Enumeration ----------------------------------------------------------------------------

using Triple = std::array<std::uint32_t, 3>;
using Pair = std::array<std::uint32_t, 2>;

// The engines are the rows of the registry (EngineKind, engines(): exactgrasp/fast/engines.hpp).
// The kind of the engine called `name` (a registry row's name; InputError otherwise).
EngineKind engine_from_name(std::string_view name);

struct EnumerateOptions {
  EngineKind engine = EngineKind::exact;
  double tolerance = -1;          // fast / double_brute only; < 0: the engine's default; NaN: an InputError
  EngineStats* stats = nullptr;   // exact / fast: the engine's counters
};

// Whether options.engine can answer for `set`: an InputError if the tolerance is NaN, or if the
// engine is a double one (fast, double_brute) and a boundary-wrench component of `set` lies
// outside what a double can compute with (fast::double_range_problem: the refusal of `enumerate
// --engine fast|double-brute`, with its message; the answer could be garbage). fc_triples and
// fc_pairs call it before they run; a caller driving an engine itself calls it first.
void check_enumeration(const ContactSet& set, const EnumerateOptions& options);

// Every FC triple i < j < k once, in lexicographic order: to `out`, or as a vector.
void fc_triples(const ContactSet& set, const std::function<void(std::uint32_t, std::uint32_t, std::uint32_t)>& out,
                const EnumerateOptions& options = {});
std::vector<Triple> fc_triples(const ContactSet& set, const EnumerateOptions& options = {});
// Every FC pair j < k, lexicographic.
void fc_pairs(const ContactSet& set, const std::function<void(std::uint32_t, std::uint32_t)>& out,
              const EnumerateOptions& options = {});
std::vector<Pair> fc_pairs(const ContactSet& set, const EnumerateOptions& options = {});

// ---- One grasp ------------------------------------------------------------------------------

// A grasp's indices checked (each < set.size(), no repeats, at least one) and sorted; InputError
// naming `where` (field "index K") otherwise.
Grasp checked_grasp(const ContactSet& set, Grasp grasp, const Where& where = {"<code>", 0, 0, ""});

// Whether the contacts of `grasp` (any number) together are force closure.
bool is_force_closure(const ContactSet& set, const Grasp& grasp);

// The signed margin of a grasp (verify.hpp's GraspExplanation::margin): > 0 iff FC, 0 exactly on
// the force-closure boundary, and `direction` a direction attaining it. Exact.
struct Margin {
  Q value;
  Wrench direction;
  double approx() const { return value.get_d(); }
};
Margin margin(const ContactSet& set, const Grasp& grasp);

// A proof that the grasp is, or is not, FC (certify in oracle.hpp, after checked_grasp), and the
// standalone checker's verdict on one (proofcheck/check_core.c for 2 and 3 contacts; a cover is
// checked as proving triples, and one of fewer than 3 contacts proves nothing): "" if it holds,
// else why not.
Certificate certificate(const ContactSet& set, const Grasp& grasp);
// `arity` is the claim (2 pairs, 3 triples; 0: the certificate's own grasp, a cover's triples).
std::string check(const ContactSet& set, const Certificate& cert, std::size_t arity = 0);

// ---- Verifying another tool's list ------------------------------------------------------------

struct VerifyOptions {
  std::size_t arity = 3;           // 3: triples, 2: pairs
  std::size_t max_explained = 1000;  // differences explained (and certified) at most
  // The planner options of `exactgrasp verify`, with its semantics (docs/formats.md):
  MarginTolerance tolerance;       // band: --tolerate-margin EPS (exact, >= 0); zero: --tolerate-zero
  bool subset = false;             // --subset: soundness only; FC grasps not listed are `unlisted`
  bool margins = false;            // --margins: every listed grasp's exact margin, and the ranking
  unsigned index_base = 0;         // --one-based: 1 (the list, the result's grasps and the texts)
};

struct VerifiedDifference {
  Grasp grasp;                    // in the list's numbering (VerifyOptions::index_base)
  bool missing = false;           // FC but not reported (else: reported but not FC)
  bool tolerated = false;         // within VerifyOptions::tolerance: not counted in missing/extra
  std::uint64_t line = 0;         // extra: the 1-based line (position) where first reported
  bool explained = false;         // false past max_explained: explanation and certificate empty
  GraspExplanation explanation;   // key, reason, exact margin, direction, boundary conditions
  Certificate certificate;        // the proof of the truth for this grasp (0-based, the proof format)
};

// --margins: one listed grasp, in list order, with its exact margin.
struct ListedMargin {
  Grasp grasp;                    // ascending, in the list's numbering
  std::uint64_t line = 0;
  Q margin;
};

struct VerifyResult {
  VerifyCounts counts;            // missing, extra, agree, tolerated_missing/extra, unlisted, reported, duplicates
  bool subset = false;
  MarginTolerance tolerance;
  unsigned index_base = 0;
  // The report's order: the real differences in grasp order, then the tolerated ones.
  std::vector<VerifiedDifference> differences;
  std::vector<Verification::Duplicate> duplicates;    // grasps listed more than once
  ReasonSummary summary;          // the explained differences by reason key (the report's summary)
  std::vector<ListedMargin> margins;  // margins = true only
  std::string ranking;            // margins = true: the report's "ranking" sentence
  bool ranked = false;            // margins = true: no listed margin is larger than the one before it
  // The command's exit status 0: tolerated and unlisted grasps are not differences.
  bool ok() const { return counts.missing == 0 && counts.extra == 0; }
};

// `reported` against the exact FC set: every grasp must have `arity` distinct indices (from
// index_base) < n + index_base, in any order (InputError naming "<reported>", its 1-based
// position as the line, and the index). The same Verification steps as `exactgrasp verify`.
VerifyResult verify(const ContactSet& set, const std::vector<Grasp>& reported, const VerifyOptions& options = {});
// A grasp list as the command line reads it (docs/formats.md; `format` for the CSV variants:
// header, columns, ids; its arity and one_based are taken from `options`), from text in memory
// (`name` in messages) or from a file; the same errors as `exactgrasp verify`.
VerifyResult verify_text(const ContactSet& set, std::string_view text, const std::string& name,
                         const VerifyOptions& options = {}, ReportFormat format = {});
VerifyResult verify_file(const ContactSet& set, const std::string& path, const VerifyOptions& options = {},
                         ReportFormat format = {});

// ---- Fuzz generators ----------------------------------------------------------------------------

// The families of degenerate contact sets (docs/fuzzing.md), by name.
std::vector<std::string> family_names();
// One deterministic case of a family: the same (family, seed, options) give the same set on
// every platform. InputError for an unknown family.
fuzz::Generated generate(std::string_view family, std::uint64_t seed, const fuzz::GenOptions& options = {});

}  // namespace exactgrasp
