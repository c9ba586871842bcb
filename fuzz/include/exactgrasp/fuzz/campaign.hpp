// Fuzz campaigns: many generated cases, every engine pair compared on each, disagreements shrunk
// and written to a corpus; deterministic sharding and resumption (docs/fuzzing.md).
//
// Case `index` (0, 1, 2, …) of a campaign is fully determined by (seed, index, family list,
// GenOptions): its family is families[index mod F], its contact set generate(family,
// Rng(case_seed(seed, index))). Shard k of N runs the indices ≡ k (mod N), so an array job of N
// shards covers exactly the cases one run would. With an output directory, the state file
// (written atomically about once a second and at the end) holds the campaign's
// parameters and the first index of the shard not yet completed (all before it are done; findings
// are written before their case counts as done), so an interrupted campaign resumes where it
// stopped, losing nothing it found. The state file is DIR/state-ID-k-of-N, ID a hash of the
// campaign's parameters, so several campaigns can share one corpus directory.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "exactgrasp/fuzz/differential.hpp"
#include "exactgrasp/fuzz/generators.hpp"

namespace exactgrasp::fuzz {

struct CampaignOptions {
  std::vector<const Family*> families;  // empty: all of families()
  std::vector<PairSpec> pairs;
  std::uint64_t seed = 1;
  std::uint64_t runs = 0;   // total cases of the whole campaign (all shards); 0: no limit
  double seconds = 0;       // wall-clock limit of this run; 0: none
  unsigned jobs = 1;
  unsigned shard = 0, shards = 1;
  GenOptions gen;
  std::string out_dir;      // "" : no corpus, no state
  bool resume = true;       // continue from DIR's state file if it matches
  bool shrink = true;
  std::size_t shrink_budget = 2000;
  std::size_t record_expected = 2;  // findings of a non-strict pair recorded per family (per run)
  std::size_t keep_per_family = 0;  // also record this many cases per family that showed no difference
  std::string fast_label = engine_entry(EngineKind::fast).name;  // engine whose differences from "exact" each entry records
  double tolerance = 0;             // of the fast engine (its shadow names the first condition)
  bool progress = true;
  std::string settings;     // what else identifies the campaign (tolerance, command), for the state
  const std::atomic<bool>* stop = nullptr;  // set asynchronously to end the campaign early
  // How grasps are numbered in the notes and the log (fuzz --one-based: 1). The .triples and
  // .pairs files stay canonical (0-based).
  unsigned index_base = 0;
  // After this many unparsable answers of the outside command with the same message (numbers
  // aside) the campaign stops (CampaignResult::stopped): its output format is wrong, not its
  // geometry. Only the first of them is shrunk. 0: never stop.
  std::size_t max_same_parse_failures = 3;
  std::string expected_output;  // what the outside command must print, for that message
  // Renumbers contact numbers in the explanation texts of the notes (index_base 1), if set.
  std::function<std::string(const std::string&)> renumber;
  // For outside-command cases: lines describing one differing grasp in the planner author's terms
  // (verify's reason and exact margin), written into the note as "verify missing i j k: LINE".
  std::function<std::vector<std::string>(const ContactSet&, std::span<const std::uint32_t>)> describe;
};

struct PairCounts {
  std::uint64_t cases = 0, differ = 0, failed = 0;  // failed: crash, timeout, unparsable
  // Cases whose only differences were within the tolerance band, and those grasps; cases where the
  // test engine listed a grasp more than once (not differences).
  std::uint64_t tolerated = 0, tolerated_grasps = 0, duplicates = 0;
};

struct CampaignResult {
  std::uint64_t first = 0, next = 0;  // shard positions: resumed at `first`, stopped before `next`
  std::uint64_t cases = 0;            // cases completed (including those of earlier runs)
  std::uint64_t cases_this_run = 0;
  double seconds = 0;
  std::map<std::string, PairCounts> pairs;                            // by pair label
  std::map<std::string, std::map<std::string, std::uint64_t>> by_family;  // pair label → family → differ
  std::map<std::string, std::uint64_t> family_cases;
  std::uint64_t recorded = 0, duplicates = 0;
  bool strict_failed = false;  // a strict pair differed
  bool interrupted = false;   // `stop` was set (a signal)
  bool deadline = false;      // `seconds` ran out
  std::string stopped;        // why the campaign stopped early by itself ("" if it did not)
  std::vector<std::string> recorded_names;
};

// Runs the campaign; progress and every strict difference (with the shrunk case as JSON) go to
// `log`. std::runtime_error if the state file belongs to another campaign.
//
// Counting: a case counts (cases, differ, failed, the per-family --record budget) only once every
// case before it in the shard is done too, and that prefix is what the state file holds; a case
// cut short by the deadline, a signal or an error is not counted and runs again on --resume. So a
// campaign killed (even by SIGKILL) and resumed reaches exactly the counts of an uninterrupted run
// with the same seed, and with --jobs 1 exactly its corpus. The deadline (`seconds`) is checked
// before every case and every shrink candidate. A corpus or state write that fails in a worker
// stops all workers; the state file keeps the last completed prefix and an OutputError (the
// reason) is thrown once the workers have stopped.
CampaignResult run_campaign(const CampaignOptions& options, const Engines& engines, std::ostream& log);

// The name of the campaign's state file in its output directory.
std::string state_file_name(const CampaignOptions& options);

// The global index of shard position `pos`.
inline std::uint64_t case_index(unsigned shard, unsigned shards, std::uint64_t pos) {
  return shard + pos * static_cast<std::uint64_t>(shards);
}
// The case of a campaign: family families[index mod F] (F = the list, or all families).
Generated campaign_case(const std::vector<const Family*>& families, std::uint64_t seed, std::uint64_t index,
                        const GenOptions& gen);

// Shrinks the case of a difference of `pair` and writes the note lines (explanations of the
// first differing triples, from exact/explain.hpp). Used by the campaign and the tests.
// `checkpoint` (if given) runs before each candidate and may throw to abandon the shrink (the
// campaign does at its deadline or on a signal).
ContactSet shrink_difference(const ContactSet& set, const PairSpec& pair, const Engines& engines,
                             std::size_t budget, std::size_t* runs = nullptr,
                             const std::function<void()>& checkpoint = {});
std::vector<std::string> explain_lines(const ContactSet& set, const Difference& d, std::size_t max_triples = 3,
                                       unsigned index_base = 0);

}  // namespace exactgrasp::fuzz
