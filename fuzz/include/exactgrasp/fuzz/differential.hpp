// Differential runs: two engines on one contact set, their answers compared.
//
// An engine is a function from a case to an Answer (its FC triples and, if it has them, FC
// pairs). The registry knows the exact engines (exact: the output-sensitive engine; brute: the
// oracle) itself; the floating-point engines and outside commands are added by the callers that
// link them (fuzz/engines.hpp, header-only: the fuzz library links the exact library only).
//
// A pair "T:R" tests engine T against the reference R: `missing` are grasps R reports and T does
// not, `extra` the other way. A strict pair must never differ (exact:brute, an outside command
// against exact): a difference is a bug. Pairs with a floating-point engine are expected to
// differ on some cases; their differences are counted findings.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/exact/wrench_table.hpp"
#include "exactgrasp/fast/engines.hpp"

namespace exactgrasp::fuzz {

using Triple = std::array<std::uint32_t, 3>;
using Pair = std::array<std::uint32_t, 2>;

struct Answer {
  enum class Status { ok, failed, timeout, unparsable };
  Status status = Status::ok;
  std::vector<Triple> triples;  // each with ascending indices, sorted (duplicates kept)
  std::vector<Pair> pairs;
  bool has_pairs = false;
  std::string message;  // why a run failed
};
const char* status_name(Answer::Status s);  // "ok", "failed", "timeout", "unparsable"

// One case, shared by the engines run on it: the exact table is built once, each engine's answer
// is computed once.
class CaseContext {
 public:
  explicit CaseContext(const ContactSet& set, std::string scratch_dir = "")
      : set_(set), scratch_(std::move(scratch_dir)) {}
  const ContactSet& set() const { return set_; }
  const WrenchTable& table();
  // A private directory for temporary files of this worker ("" if none was given).
  const std::string& scratch_dir() const { return scratch_; }
  std::map<std::string, Answer, std::less<>> answers;

 private:
  const ContactSet& set_;
  std::string scratch_;
  std::optional<WrenchTable> table_;
};

using EngineFn = std::function<Answer(CaseContext&)>;
// Whether a difference on one grasp (ascending indices) of the case's contact set is within the
// outside tool's tolerance band (fuzz --tolerate-margin: the exact margin, verify/verify.hpp).
using ToleranceFn = std::function<bool(const ContactSet&, std::span<const std::uint32_t>)>;
struct EngineDef {
  std::string name;
  EngineFn run;
  bool exact = false;  // decides exactly: a pair of two exact engines is strict
};

// The engine registry's row `entry` (fast/engines.hpp) as a fuzz engine: its FC triples and
// pairs, an exact engine's on the case's one wrench table; `tolerance` for a tolerant one.
EngineFn registry_engine(const EngineEntry& entry, double tolerance);

class Engines {
 public:
  Engines();  // the registry's exact engines (exact, brute)
  void add(std::string name, EngineFn run, bool exact);
  const EngineDef* find(std::string_view name) const;
  std::vector<std::string> names() const;
  // The answer of engine `name` on the case (computed once per context). Exceptions thrown by the
  // engine become Status::failed.
  const Answer& run(std::string_view name, CaseContext& c) const;
  // Differences of pairs with the outside command ("cmd") that `fn` accepts are tolerated.
  void set_tolerance(ToleranceFn fn) { tolerance_ = std::move(fn); }
  const ToleranceFn& tolerance() const { return tolerance_; }

 private:
  std::vector<EngineDef> defs_;
  ToleranceFn tolerance_;
};

struct PairSpec {
  std::string test, ref;
  bool strict = false;
  std::string label() const { return test + ":" + ref; }
};
// "exact:brute,fast:exact": comma-separated T:R pairs of known engines. std::invalid_argument
// with a message on anything else. A pair is strict if both engines are exact, or if T is an
// outside command ("cmd") and R exact.
std::vector<PairSpec> parse_pairs(std::string_view spec, const Engines& engines);

struct Difference {
  Answer::Status status = Answer::Status::ok;  // of either engine (ok: the two lists differ)
  std::string message;
  std::vector<Triple> missing, extra;  // triples of ref not in test, and of test not in ref
  std::vector<Pair> missing_pairs, extra_pairs;
  // Not differences (any() ignores them): grasps the test engine listed more than once (as
  // verify's "duplicate"), and differences within the tolerance band (Engines::set_tolerance).
  std::vector<Triple> duplicates;
  std::vector<Triple> tolerated_missing, tolerated_extra;
  std::vector<Pair> tolerated_missing_pairs, tolerated_extra_pairs;
  std::size_t tolerated() const {
    return tolerated_missing.size() + tolerated_extra.size() + tolerated_missing_pairs.size() +
           tolerated_extra_pairs.size();
  }
  bool any() const {
    return status != Answer::Status::ok || !missing.empty() || !extra.empty() || !missing_pairs.empty() ||
           !extra_pairs.empty();
  }
};
// Compares test against ref on the case (pairs only if both engines report them).
Difference compare(const PairSpec& pair, const Engines& engines, CaseContext& c);

// Canonical answers of the exact engines (for corpus files).
std::vector<Triple> exact_triples(const WrenchTable& t);
// The fast engine's shadow on a case (docs/fast.md): one note line naming the first condition
// and row whose evaluation saw a sign of the double kernel differ from the exact one, with the
// anchor, the contacts and the sign ("fast first condition A.2 row 5, anchor 0, contacts 1 3: …"),
// or "none" and the first disagreeing decision when no condition's sign differed.
std::string fast_first_condition(const ContactSet& set, double tolerance);
std::vector<Pair> exact_pairs(const WrenchTable& t);

// ---- Outside commands ----

struct CommandResult {
  bool started = false;
  bool timed_out = false;
  int exit_status = -1;  // exit code, or 128 + signal number
  std::string out;       // stdout (at most 64 MiB kept)
  std::string err;       // the first 4 KiB of stderr
};
// Replaces "{contacts}" in `command` by the (shell-quoted) path of a JSON file holding `set`, and
// "{contacts.txt}" by a plain-text one (x y lx ly rx ry per line), written atomically into
// `scratch_dir`, runs it with /bin/sh -c in its own process group, and kills that group after
// `timeout_seconds`.
CommandResult run_command(const std::string& command, const ContactSet& set, const std::string& scratch_dir,
                          double timeout_seconds);

// The process part of run_command: `cmd` with /bin/sh -c, its own process group, stdin /dev/null,
// killed after `timeout_seconds` (the spatial fuzzer substitutes its own files).
CommandResult run_shell(const std::string& cmd, double timeout_seconds);
// `s` single-quoted for /bin/sh.
std::string quote_for_shell(const std::string& s);

// A fresh private temporary directory (mkdtemp under $TMPDIR or /tmp); removed by remove_tree.
std::string make_scratch_dir();
void remove_tree(const std::string& dir);

}  // namespace exactgrasp::fuzz
