// The engine registry: one row per enumeration engine (name, help line, what it supports and the
// functions that run it), read by the command line, the API, the Python module and the fuzzer.
// Adding an engine is adding a row to engines() (fast/src/engines.cpp). It lives in fast/ because
// its rows name the double engines (fast/) as well as the exact ones (exact/); every user of it
// links exactgrasp_fast already. Light on purpose: declarations only, no Eigen, no GMP headers.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace exactgrasp {

struct ContactSet;
class WrenchTable;
struct EngineStats;
struct FilterStats;
class BufferedSink;
struct EnumerationOptions;

// exact: the output-sensitive engine on exact filtered signs (the default; docs/engine.md).
// brute: every triple through the oracle. fast: the same engine on doubles with a relative
// tolerance (not exact; docs/fast.md). double_brute: the naive double peer.
enum class EngineKind { exact, brute, fast, double_brute };

// One run's input: the contact set, the tolerance (tolerant engines only) and the exact engines'
// wrench table, built on first use or borrowed from a caller that has one.
class EngineInput {
 public:
  EngineInput(const ContactSet& set, double tolerance, const WrenchTable* table = nullptr);
  ~EngineInput();
  EngineInput(const EngineInput&) = delete;
  EngineInput& operator=(const EngineInput&) = delete;
  const ContactSet& set() const { return set_; }
  double tolerance() const { return tolerance_; }
  const WrenchTable& table();

 private:
  const ContactSet& set_;
  double tolerance_;
  const WrenchTable* borrowed_;
  std::unique_ptr<WrenchTable> own_;
};

using TripleOut = std::function<void(std::uint32_t, std::uint32_t, std::uint32_t)>;
using PairList = std::vector<std::array<std::uint32_t, 2>>;

struct EngineEntry {
  EngineKind kind;
  const char* name;       // --engine NAME, engine_from_name, the fuzzer's engine name
  const char* help;       // the --help line(s) after "--engine NAME" ('\n' continues the text)
  bool exact;             // every decision exact (else tolerant: doubles, takes --tolerance)
  bool pairs;             // answers the FC pairs (--pairs)
  // The output-sensitive driver: --threads N (else one thread), --case-b, EngineStats (--stats)
  // and the n x n bitmaps bounded by --max-memory. Every engine takes --shard (the others keep
  // the shard's anchors of every triple).
  bool threads;
  bool shadow;            // --shadow: the exact conditions checked alongside, decision by decision
  double default_tolerance;  // tolerant engines: the tolerance without --tolerance
  // Every FC triple i < j < k once, lexicographic; `stats` (threads engines) the counters.
  void (*triples)(EngineInput& in, const TripleOut& out, EngineStats* stats);
  // Every FC pair j < k, lexicographic.
  PairList (*fc_pairs)(EngineInput& in, EngineStats* stats);
  // threads engines only (else null): the FC triples of opt.anchors on `threads` threads through
  // `sink` (exact_enumerate / fast_enumerate); `filter` the exact filter's counters, summed.
  std::uint64_t (*enumerate)(EngineInput& in, unsigned threads, BufferedSink& sink,
                             const std::function<void(std::string_view)>& write, const EnumerationOptions& opt,
                             EngineStats* stats, FilterStats* filter);
};

// Every engine, the default (exact) first: the order of usage lines and messages.
std::span<const EngineEntry> engines();
// The row named `name`, or null.
const EngineEntry* find_engine(std::string_view name);
// The row of `kind`.
const EngineEntry& engine_entry(EngineKind kind);
// The names of the rows `keep` accepts, in registry order, joined by ", " and `last` before the
// last one: engine_names(nullptr, " or ") is "exact, fast, brute or double-brute".
std::string engine_names(bool (*keep)(const EngineEntry&), std::string_view last, std::string_view sep = ", ");
// Row filters for engine_names.
inline bool is_exact_engine(const EngineEntry& e) { return e.exact; }
inline bool is_tolerant_engine(const EngineEntry& e) { return !e.exact; }
// "  --engine NAME  HELP" lines for --help, the exact engines first, then the tolerant ones; the
// help text starts at `column`.
std::string engine_help_lines(std::size_t column);

}  // namespace exactgrasp
