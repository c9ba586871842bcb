#include "exactgrasp/fuzz/corpus.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <stdexcept>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

namespace exactgrasp::fuzz {

std::string canonical_json(const ContactSet& set) {
  std::string s = "{\"contacts\": [";
  for (std::size_t k = 0; k < set.size(); ++k) {
    const Contact& c = set.contacts[k];
    s += k ? ",\n  " : "\n  ";
    s += "{\"p\": [\"" + to_text(c.p.x) + "\", \"" + to_text(c.p.y) + "\"], \"edges\": [[\"" + to_text(c.left.x) +
         "\", \"" + to_text(c.left.y) + "\"], [\"" + to_text(c.right.x) + "\", \"" + to_text(c.right.y) + "\"]]}";
  }
  s += set.size() ? "\n]}\n" : "]}\n";
  return s;
}

std::string canonical_text(const ContactSet& set) {
  std::string s = "# x y lx ly rx ry\n";
  for (const auto& c : set.contacts)
    s += to_text(c.p.x) + " " + to_text(c.p.y) + " " + to_text(c.left.x) + " " + to_text(c.left.y) + " " +
         to_text(c.right.x) + " " + to_text(c.right.y) + "\n";
  return s;
}

std::uint64_t content_hash(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : bytes) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string format_triples(const std::vector<Triple>& t) {
  std::string s;
  for (const auto& [i, j, k] : t) s += std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(k) + "\n";
  return s;
}
std::string format_pairs(const std::vector<Pair>& p) {
  std::string s;
  for (const auto& [i, j] : p) s += std::to_string(i) + " " + std::to_string(j) + "\n";
  return s;
}

namespace {

void make_dirs(const std::string& dir) {
  std::string cur;
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    pos = dir.find('/', pos + 1);
    cur = dir.substr(0, pos);
    if (cur.empty()) continue;
    if (::mkdir(cur.c_str(), 0777) != 0 && errno != EEXIST)
      throw std::runtime_error("cannot create directory '" + cur + "'");
  }
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) throw std::runtime_error("'" + dir + "' is not a directory");
}

}  // namespace

std::vector<std::string> corpus_cases(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      if (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0 && name.find(".tmp-") == std::string::npos)
        out.push_back(name.substr(0, name.size() - 5));
    }
    ::closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

Corpus::Corpus(std::string dir) : dir_(std::move(dir)) {
  make_dirs(dir_);
  remove_stale_temporaries(dir_);  // what a SIGKILLed campaign left half-written
  for (const auto& name : corpus_cases(dir_)) {
    const std::size_t dash = name.rfind('-');
    if (dash == std::string::npos || name.size() - dash != 17) continue;
    hashes_.insert(std::stoull(name.substr(dash + 1), nullptr, 16));
  }
}

bool Corpus::contains(std::uint64_t hash) const {
  std::lock_guard<std::mutex> lock(mu_);
  return hashes_.count(hash) != 0;
}

std::string Corpus::add(const ContactSet& set, const Finding& f, const std::vector<Triple>& triples,
                        const std::vector<Pair>& pairs, const std::vector<std::string>& fast_lines) {
  const std::string json = canonical_json(set);
  const std::uint64_t h = content_hash(json);
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!hashes_.insert(h).second) return "";
  }
  const std::string name = (f.family.empty() ? std::string("case") : f.family) + "-" + hex16(h);
  const std::string base = dir_ + "/" + name;
  std::string note = "# exactgrasp fuzz: " + name + "\n";
  note += "family " + f.family + "\n";
  note += f.pair.empty() ? std::string("kept: no difference found (a regression seed)\n") : "engines " + f.pair + "\n";
  note += "seed " + std::to_string(f.seed) + " case " + std::to_string(f.index) + "\n";
  note += "contacts " + std::to_string(set.size()) + " (shrunk from " + std::to_string(f.original_n) + " in " +
          std::to_string(f.shrink_runs) + " runs)\n";
  if (f.diff.status != Answer::Status::ok) note += "status " + std::string(status_name(f.diff.status)) + ": " + f.diff.message + "\n";
  if (f.index_base)
    note += "indexing " + std::to_string(f.index_base) +
            "-based: every contact number of this note; NAME.triples and NAME.pairs are canonical (0-based)\n";
  auto grasp = [&](const auto& g) {
    std::string s;
    for (auto x : g) s += " " + std::to_string(std::uint64_t{x} + f.index_base);
    return s;
  };
  for (const auto& t : f.diff.missing) note += "missing" + grasp(t) + "\n";
  for (const auto& t : f.diff.extra) note += "extra" + grasp(t) + "\n";
  for (const auto& t : f.diff.missing_pairs) note += "missing-pair" + grasp(t) + "\n";
  for (const auto& t : f.diff.extra_pairs) note += "extra-pair" + grasp(t) + "\n";
  for (const auto& t : f.diff.duplicates) note += "duplicate" + grasp(t) + "\n";
  for (const auto& t : f.diff.tolerated_missing) note += "tolerated-missing" + grasp(t) + "\n";
  for (const auto& t : f.diff.tolerated_extra) note += "tolerated-extra" + grasp(t) + "\n";
  for (const auto& line : f.notes) note += line + "\n";
  for (const auto& line : fast_lines) note += line + "\n";
  write_file_atomic(base + ".triples", format_triples(triples));
  write_file_atomic(base + ".pairs", format_pairs(pairs));
  write_file_atomic(base + ".note", note);
  write_file_atomic(base + ".json", json);  // last: its presence marks a complete case
  return name;
}

}  // namespace exactgrasp::fuzz
