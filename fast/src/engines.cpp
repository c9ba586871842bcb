// The engine registry (engines.hpp): the rows, and the thin functions that run each engine.
#include "exactgrasp/fast/engines.hpp"

#include <algorithm>

#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/wrench_table.hpp"
#include "exactgrasp/fast/double_brute.hpp"
#include "exactgrasp/fast/double_range.hpp"
#include "exactgrasp/fast/fast_engine.hpp"

namespace exactgrasp {

EngineInput::EngineInput(const ContactSet& set, double tolerance, const WrenchTable* table)
    : set_(set), tolerance_(tolerance), borrowed_(table) {}

EngineInput::~EngineInput() = default;

const WrenchTable& EngineInput::table() {
  if (borrowed_) return *borrowed_;
  if (!own_) own_ = std::make_unique<WrenchTable>(set_);
  return *own_;
}

namespace {

void exact_triples(EngineInput& in, const TripleOut& out, EngineStats* stats) {
  exact_fc_triples(in.table(), out, stats);
}
PairList exact_pairs(EngineInput& in, EngineStats* stats) { return exact_fc_pairs(in.table(), stats); }
std::uint64_t exact_run(EngineInput& in, unsigned threads, BufferedSink& sink,
                        const std::function<void(std::string_view)>& write, const EnumerationOptions& opt,
                        EngineStats* stats, FilterStats* filter) {
  return exact_enumerate(in.table(), threads, sink, write, opt, stats, filter);
}

void brute_triples(EngineInput& in, const TripleOut& out, EngineStats*) { for_each_fc_triple(in.table(), out); }
PairList brute_pairs(EngineInput& in, EngineStats*) { return fc_pairs(in.table()); }

// The tolerant engines first refuse what doubles cannot compute with (fast/double_range.hpp).
void fast_triples(EngineInput& in, const TripleOut& out, EngineStats* stats) {
  fast::require_double_range(in.set());
  fast::fast_fc_triples(in.set(), in.tolerance(), out, stats);
}
PairList fast_pairs(EngineInput& in, EngineStats* stats) {
  fast::require_double_range(in.set());
  return fast::fast_fc_pairs(in.set(), in.tolerance(), stats);
}
std::uint64_t fast_run(EngineInput& in, unsigned threads, BufferedSink& sink,
                       const std::function<void(std::string_view)>& write, const EnumerationOptions& opt,
                       EngineStats* stats, FilterStats*) {
  fast::require_double_range(in.set());
  return fast::fast_enumerate(in.set(), in.tolerance(), threads, sink, write, opt, stats);
}

void double_brute_triples(EngineInput& in, const TripleOut& out, EngineStats*) {
  fast::require_double_range(in.set());
  for (const auto& [i, j, k] : fast::double_fc_triples(in.set(), in.tolerance())) out(i, j, k);
}
PairList double_brute_pairs(EngineInput& in, EngineStats*) {
  fast::require_double_range(in.set());
  return fast::double_fc_pairs(in.set(), in.tolerance());
}

// kind, name, help, exact, pairs, threads, shadow, default tolerance, triples, pairs, enumerate.
const EngineEntry kEngines[] = {
    {EngineKind::exact, "exact", "the output-sensitive engine, every decision exact (default)", true, true, true,
     false, 0.0, exact_triples, exact_pairs, exact_run},
    {EngineKind::fast, "fast",
     "the output-sensitive engine in doubles: a determinant within T times\n"
     "the sum of its terms' absolute values counts as 0 (docs/fast.md)",
     false, true, true, true, fast::kDefaultTolerance, fast_triples, fast_pairs, fast_run},
    {EngineKind::brute, "brute", "the exact brute-force oracle: every triple tested, O(n^3)", true, true, false,
     false, 0.0, brute_triples, brute_pairs, nullptr},
    {EngineKind::double_brute, "double-brute", "the brute force in doubles (a peer to compare against)", false,
     true, false, false, 0.0, double_brute_triples, double_brute_pairs, nullptr},
};

}  // namespace

std::span<const EngineEntry> engines() { return kEngines; }

const EngineEntry* find_engine(std::string_view name) {
  for (const auto& e : kEngines)
    if (name == e.name) return &e;
  return nullptr;
}

const EngineEntry& engine_entry(EngineKind kind) {
  for (const auto& e : kEngines)
    if (e.kind == kind) return e;
  return kEngines[0];  // unreachable: every kind has a row (test_engines checks it)
}

std::string engine_names(bool (*keep)(const EngineEntry&), std::string_view last, std::string_view sep) {
  std::vector<std::string_view> names;
  for (const auto& e : kEngines)
    if (!keep || keep(e)) names.emplace_back(e.name);
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) s += i + 1 == names.size() ? last : sep;
    s += names[i];
  }
  return s;
}

std::string engine_help_lines(std::size_t column) {
  std::string s;
  for (const bool exact : {true, false})
    for (const auto& e : kEngines) {
      if (e.exact != exact) continue;
      std::string line = "  --engine " + std::string(e.name);
      line.resize(std::max(column, line.size() + 2), ' ');
      for (const char* h = e.help; *h; ++h) {
        line += *h;
        if (*h == '\n') line.append(column, ' ');
      }
      s += line + "\n";
    }
  return s;
}

}  // namespace exactgrasp
