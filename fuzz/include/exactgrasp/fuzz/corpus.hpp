// The corpus of shrunk findings (docs/fuzzing.md "Corpus"): per case NAME = FAMILY-HASH,
//   NAME.json     the contact set (docs/formats.md, explicit edges, canonical text)
//   NAME.triples  its exact FC triples, canonical grasp list (written by the tool)
//   NAME.pairs    its exact FC pairs, canonical
//   NAME.note     what was found: engine pair, missing/extra grasps, the conditions at fault, and
//                 the fast engine's recorded differences ("fast missing i j k" / "fast extra i j k")
// HASH is the 64-bit FNV-1a hash (16 hex digits) of the canonical JSON, so reruns deduplicate.
// Each file is written atomically (temporary name, then rename); the .json is written last, so a
// case whose .json exists is complete.
#pragma once
#include <cstdint>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "exactgrasp/exact/output_file.hpp"
#include "exactgrasp/exact/contact.hpp"
#include "exactgrasp/fuzz/differential.hpp"

namespace exactgrasp::fuzz {

// {"contacts": [ {"p": ["x", "y"], "edges": [["lx", "ly"], ["rx", "ry"]]}, … ]}, one contact per line.
std::string canonical_json(const ContactSet& set);
// "x y lx ly rx ry" per line.
std::string canonical_text(const ContactSet& set);
std::uint64_t content_hash(std::string_view bytes);
std::string hex16(std::uint64_t h);

std::string format_triples(const std::vector<Triple>& t);
std::string format_pairs(const std::vector<Pair>& p);

// exactgrasp::write_file_atomic (exact/output_file.hpp): through a temporary in the same
// directory and rename(2); an OutputError (a std::runtime_error) naming the reason if it cannot.
using exactgrasp::write_file_atomic;

// What a corpus entry records besides the contact set.
struct Finding {
  std::string family;
  std::string pair;         // "exact:brute", "fast:exact", "cmd:exact", or "" for a recorded case
  std::uint64_t seed = 0, index = 0;
  std::size_t original_n = 0;
  std::size_t shrink_runs = 0;
  Difference diff;          // on the shrunk set
  std::vector<std::string> notes;  // extra lines for the note ("condition …", "explain …")
  unsigned index_base = 0;  // how the note numbers contacts (fuzz --one-based: 1)
};

class Corpus {
 public:
  // Creates `dir` if needed and reads the hashes of the cases already there.
  explicit Corpus(std::string dir);
  const std::string& dir() const { return dir_; }
  bool contains(std::uint64_t hash) const;
  // Writes the case (unless its hash is already there): returns its name, or "" if it was a
  // duplicate. `fast_lines` are the "fast missing/extra" lines to record. Thread-safe.
  std::string add(const ContactSet& set, const Finding& f, const std::vector<Triple>& triples,
                  const std::vector<Pair>& pairs, const std::vector<std::string>& fast_lines);

 private:
  std::string dir_;
  mutable std::mutex mu_;
  std::set<std::uint64_t> hashes_;
};

// Every corpus case name (NAME of NAME.json) in `dir`, sorted.
std::vector<std::string> corpus_cases(const std::string& dir);

}  // namespace exactgrasp::fuzz
