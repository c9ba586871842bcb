#include "exactgrasp/fuzz/campaign.hpp"

#include <chrono>
#include <exception>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <sys/stat.h>
#include <unistd.h>

#include <mpfr.h>

#include "exactgrasp/exact/explain.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/shrink.hpp"

namespace exactgrasp::fuzz {

Generated campaign_case(const std::vector<const Family*>& fams, std::uint64_t seed, std::uint64_t index,
                        const GenOptions& gen) {
  const Family* f;
  if (fams.empty()) f = &families()[index % families().size()];
  else f = fams[index % fams.size()];
  Rng rng(case_seed(seed, index));
  return generate(*f, rng, gen);
}

namespace {

bool same_kind(const Difference& a, const Difference& b) {
  if (a.status != b.status) return false;
  if (a.status != Answer::Status::ok) return true;
  // Keep the kind of list difference: triples, or pairs only.
  const bool at = !a.missing.empty() || !a.extra.empty(), bt = !b.missing.empty() || !b.extra.empty();
  return at == bt;
}

std::string grasp_text(const auto& g, unsigned base = 0) {
  std::string s;
  for (auto x : g) s += (s.empty() ? "" : " ") + std::to_string(std::uint64_t{x} + base);
  return s;
}

// A message with its numbers taken out: parse failures that differ only in a line or an index
// are the same failure.
std::string without_numbers(const std::string& m) {
  std::string s;
  for (char ch : m)
    if (ch < '0' || ch > '9') s += ch;
    else if (s.empty() || s.back() != '#') s += '#';
  return s;
}

std::string summary_text(const Difference& d, unsigned base) {
  if (d.status != Answer::Status::ok) return std::string(status_name(d.status)) + " (" + d.message + ")";
  std::string s = "missing " + std::to_string(d.missing.size()) + " extra " + std::to_string(d.extra.size());
  if (!d.missing_pairs.empty() || !d.extra_pairs.empty())
    s += ", pairs missing " + std::to_string(d.missing_pairs.size()) + " extra " + std::to_string(d.extra_pairs.size());
  std::size_t shown = 0;
  for (const auto& t : d.missing)
    if (shown++ < 3) s += "; missing " + grasp_text(t, base);
  for (const auto& t : d.extra)
    if (shown++ < 3) s += "; extra " + grasp_text(t, base);
  if (base) s += " (1-based)";
  return s;
}

}  // namespace

ContactSet shrink_difference(const ContactSet& set, const PairSpec& pair, const Engines& engines, std::size_t budget,
                             std::size_t* runs, const std::function<void()>& checkpoint) {
  std::string scratch;
  if (pair.test == "cmd" || pair.ref == "cmd") scratch = make_scratch_dir();
  struct Cleanup {
    std::string& dir;
    ~Cleanup() { remove_tree(dir); }
  } cleanup{scratch};
  CaseContext c0(set, scratch);
  const Difference d0 = compare(pair, engines, c0);
  ShrinkStats st;
  ContactSet out = set;
  if (d0.any()) {
    out = shrink(
        set,
        [&](const ContactSet& cand) {
          if (checkpoint) checkpoint();
          CaseContext c(cand, scratch);
          const Difference d = compare(pair, engines, c);
          return d.any() && same_kind(d, d0);
        },
        budget, &st);
  }
  if (runs) *runs = st.runs;
  return out;
}

std::vector<std::string> explain_lines(const ContactSet& set, const Difference& d, std::size_t max_triples,
                                       unsigned base) {
  std::vector<std::string> out;
  std::size_t done = 0;
  auto one = [&](const Triple& t, const char* what) {
    if (done++ >= max_triples) return;
    try {
      const Explanation e = explain_triple(set, t[0], t[1], t[2]);
      out.push_back(std::string("explain ") + what + " " + grasp_text(t, base) + ": " + (e.fc ? "FC" : "not FC") +
                    (e.found ? ", found by a case condition" : ", no case condition holds"));
      std::size_t lines = 0;
      for (const auto& r : e.reasons)
        if (lines++ < 4) out.push_back("  reason " + r);
      for (const auto& r : e.degenerate)
        if (lines++ < 8) out.push_back("  degenerate " + r);
    } catch (const std::exception& ex) {
      out.push_back(std::string("explain ") + what + " " + grasp_text(t, base) + ": (no explanation: " + ex.what() + ")");
    }
  };
  for (const auto& t : d.missing) one(t, "missing");
  for (const auto& t : d.extra) one(t, "extra");
  return out;
}

namespace {

std::string join_families(const std::vector<const Family*>& f) {
  if (f.empty()) return "all";
  std::string s;
  for (auto* x : f) s += (s.empty() ? "" : ",") + x->name;
  return s;
}
std::string join_pairs(const std::vector<PairSpec>& p) {
  std::string s;
  for (const auto& x : p) s += (s.empty() ? "" : ",") + x.label();
  return s;
}

struct State {
  std::uint64_t next = 0, cases = 0;
  std::map<std::string, PairCounts> pairs;
  std::map<std::string, std::map<std::string, std::uint64_t>> by_family;
  std::map<std::string, std::uint64_t> family_cases;
  std::map<std::pair<std::string, std::string>, std::uint64_t> recorded;  // (pair, family) → recorded
};

// What one completed case adds to the counts; folded into State in shard order.
struct Contribution {
  std::string family;
  std::vector<bool> differ, failed, duplicated;  // per pair of the campaign
  std::vector<std::size_t> tolerated;             // tolerated differences (grasps), per pair
  std::vector<std::pair<std::string, std::string>> recorded;
};

std::string identity(const CampaignOptions& o) {
  std::string s;
  s += "seed " + std::to_string(o.seed) + "\n";
  s += "families " + join_families(o.families) + "\n";
  s += "engines " + join_pairs(o.pairs) + "\n";
  s += "contacts " + std::to_string(o.gen.min_n) + " " + std::to_string(o.gen.max_n) + "\n";
  s += "shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) + "\n";
  s += "settings " + o.settings + "\n";
  return s;
}

std::string state_text(const CampaignOptions& o, const State& st) {
  std::string s = "exactgrasp-fuzz-state 1\n" + identity(o);
  s += "next " + std::to_string(st.next) + "\n";
  s += "cases " + std::to_string(st.cases) + "\n";
  for (const auto& [p, c] : st.pairs)
    s += "pair " + p + " " + std::to_string(c.cases) + " " + std::to_string(c.differ) + " " + std::to_string(c.failed) + "\n";
  for (const auto& [p, c] : st.pairs)
    if (c.tolerated || c.duplicates)
      s += "tolerated " + p + " " + std::to_string(c.tolerated) + " " + std::to_string(c.tolerated_grasps) + " " +
           std::to_string(c.duplicates) + "\n";
  for (const auto& [f, n] : st.family_cases) s += "family-cases " + f + " " + std::to_string(n) + "\n";
  for (const auto& [p, m] : st.by_family)
    for (const auto& [f, n] : m) s += "differ " + p + " " + f + " " + std::to_string(n) + "\n";
  for (const auto& [k, n] : st.recorded)
    s += "recorded " + (k.first.empty() ? std::string("-") : k.first) + " " + k.second + " " + std::to_string(n) + "\n";
  return s;
}

// Reads a state file; false if there is none. Throws if it belongs to another campaign.
bool read_state(const std::string& path, const CampaignOptions& o, State& st) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode))
    throw std::runtime_error("the state file '" + path + "' is not a regular file");
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const std::string want = "exactgrasp-fuzz-state 1\n" + identity(o);
  if (text.compare(0, want.size(), want) != 0)
    throw std::runtime_error("the state file '" + path +
                             "' belongs to another campaign (seed, families, engines, contacts, shard or settings "
                             "differ); use another --out directory, or --fresh to start over");
  std::istringstream rest(text.substr(want.size()));
  std::string key;
  while (rest >> key) {
    if (key == "next") rest >> st.next;
    else if (key == "cases") rest >> st.cases;
    else if (key == "pair") {
      std::string p;
      PairCounts c;
      rest >> p >> c.cases >> c.differ >> c.failed;
      PairCounts& old = st.pairs[p];
      old.cases = c.cases, old.differ = c.differ, old.failed = c.failed;
    } else if (key == "tolerated") {
      std::string p;
      rest >> p;
      PairCounts& q = st.pairs[p];
      rest >> q.tolerated >> q.tolerated_grasps >> q.duplicates;
    } else if (key == "family-cases") {
      std::string f;
      std::uint64_t n = 0;
      rest >> f >> n;
      st.family_cases[f] = n;
    } else if (key == "recorded") {
      std::string p, f;
      std::uint64_t n = 0;
      rest >> p >> f >> n;
      st.recorded[{p == "-" ? std::string() : p, f}] = n;
    } else if (key == "differ") {
      std::string p, f;
      std::uint64_t n = 0;
      rest >> p >> f >> n;
      st.by_family[p][f] = n;
    } else {
      std::string skip;
      std::getline(rest, skip);
    }
  }
  return true;
}

}  // namespace

std::string state_file_name(const CampaignOptions& o) {
  return "state-" + hex16(content_hash(identity(o))).substr(0, 8) + "-" + std::to_string(o.shard) + "-of-" +
         std::to_string(o.shards);
}

CampaignResult run_campaign(const CampaignOptions& o, const Engines& engines, std::ostream& log) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  if (o.shards == 0 || o.shard >= o.shards) throw std::invalid_argument("shard must be k/N with 0 <= k < N");
  if (!(o.seconds >= 0) || o.seconds > 1e9) throw std::invalid_argument("the time limit must be 0 (none) or in (0, 1e9] s");
  const bool timed = o.seconds > 0;
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timed ? o.seconds : 0));
  std::unique_ptr<Corpus> corpus;
  std::string state_path;
  State st;
  if (!o.out_dir.empty()) {
    corpus = std::make_unique<Corpus>(o.out_dir);
    state_path = o.out_dir + "/" + state_file_name(o);
    if (o.resume) read_state(state_path, o, st);
  }
  for (const auto& p : o.pairs) st.pairs[p.label()];
  CampaignResult res;
  res.first = st.next;
  const std::uint64_t cases_before = st.cases;

  // Shard positions; pos is done once its case is compared and any finding written. Its
  // contribution waits in `pending` until every position before it is done too.
  std::mutex mu;  // guards st, res, pending, recorded_per, error
  std::map<std::uint64_t, Contribution> pending;
  std::atomic<std::uint64_t> next_pos{st.next};
  std::atomic<bool> halt{false};
  std::exception_ptr error;  // the first failure of a worker or of a state write
  std::map<std::pair<std::string, std::string>, std::uint64_t> recorded_per = st.recorded;  // live, this run
  std::map<std::string, std::size_t> parse_failures;  // unparsable answers by message, numbers aside
  const std::uint64_t limit_pos =
      o.runs == 0 ? UINT64_MAX : (o.runs > o.shard ? (o.runs - o.shard + o.shards - 1) / o.shards : 0);

  struct Abandoned {};  // the deadline, a signal or another worker's error cut a case short
  auto must_stop = [&]() {
    if (halt.load()) return true;
    if (o.stop && o.stop->load()) return true;
    return timed && Clock::now() >= deadline;
  };
  auto checkpoint = [&]() {
    if (must_stop()) throw Abandoned{};
  };

  auto fold = [&](std::uint64_t pos, Contribution c) {  // under mu
    pending.emplace(pos, std::move(c));
    while (!pending.empty() && pending.begin()->first == st.next) {
      const Contribution& k = pending.begin()->second;
      ++st.cases;
      ++st.family_cases[k.family];
      for (std::size_t q = 0; q < o.pairs.size(); ++q) {
        PairCounts& pc = st.pairs[o.pairs[q].label()];
        ++pc.cases;
        if (k.differ[q]) ++pc.differ, ++st.by_family[o.pairs[q].label()][k.family];
        if (k.failed[q]) ++pc.failed;
        if (!k.differ[q] && k.tolerated[q]) ++pc.tolerated;
        pc.tolerated_grasps += k.tolerated[q];
        if (k.duplicated[q]) ++pc.duplicates;
      }
      for (const auto& r : k.recorded) ++st.recorded[r];
      pending.erase(pending.begin());
      ++st.next;
    }
  };

  // A difference of `pair` on case `index` (pair == nullptr: a case kept without a difference).
  // Returns whether it counted against the family's --record budget.
  auto finding = [&](const Generated& g, std::uint64_t index, const PairSpec* pp, const Difference& d) {
    const PairSpec pair = pp ? *pp : PairSpec{"", "", false};
    bool record;
    {
      std::lock_guard<std::mutex> lock(mu);
      auto& n = recorded_per[{pair.label(), g.family}];
      record = pair.strict || n < (pp ? o.record_expected : o.keep_per_family);
      if (record && !pair.strict) ++n;
    }
    if (!record || (!pp && !corpus)) return record && !pair.strict;
    const bool cmd = pair.test == "cmd" || pair.ref == "cmd";
    // An unparsable answer seen before (same message, numbers aside) is a format problem, not
    // a new finding: not worth another shrink.
    bool repeat_failure = false;
    if (d.status == Answer::Status::unparsable) {
      std::lock_guard<std::mutex> lock(mu);
      repeat_failure = parse_failures[without_numbers(d.message)] > 1;
    }
    std::size_t runs = 0;
    const ContactSet small = (o.shrink && pp && !repeat_failure)
                                 ? shrink_difference(g.set, pair, engines, o.shrink_budget, &runs, checkpoint)
                                 : g.set;
    checkpoint();
    std::string scratch;
    if (cmd) scratch = make_scratch_dir();
    struct Cleanup {
      std::string& dir;
      ~Cleanup() { remove_tree(dir); }
    } cleanup{scratch};
    CaseContext c(small, scratch);
    Finding f;
    f.family = g.family;
    f.pair = pp ? pair.label() : "";
    f.seed = o.seed;
    f.index = index;
    f.original_n = g.set.size();
    f.shrink_runs = runs;
    if (pp) f.diff = compare(pair, engines, c);
    if (pp && !f.diff.any()) f.diff = d;  // (the shrinker keeps the failure; a flaky command may not)
    f.index_base = o.index_base;
    f.notes.push_back("condition " + (find_family(g.family) ? find_family(g.family)->condition : std::string("?")));
    for (auto& line : explain_lines(small, f.diff, 3, o.index_base))
      f.notes.push_back(o.renumber ? o.renumber(line) : line);
    std::vector<std::string> fast_lines;
    if (cmd) {
      // The outside tool's settings (its command, tolerance band, output format), not the fast
      // engine's: this case is about the outside tool.
      const std::size_t at = o.settings.find("command=");
      fast_lines.push_back("outside-command " + (at == std::string::npos ? o.settings : o.settings.substr(at)));
      // The planner author's view of the first differing grasps: verify's reason and margin.
      if (o.describe) {
        std::size_t shown = 0;
        const auto say = [&](const auto& grasp, const char* what) {
          if (shown++ >= 3) return;
          for (const auto& line : o.describe(small, std::span<const std::uint32_t>(grasp.data(), grasp.size())))
            fast_lines.push_back(std::string(what) + " " + grasp_text(grasp, o.index_base) + ": " + line);
        };
        for (const auto& t : f.diff.missing) say(t, "verify missing");
        for (const auto& t : f.diff.extra) say(t, "verify extra");
      }
    } else if (engines.find(o.fast_label)) {  // the answer is cached when the pair was fast:exact
      const Difference fd = compare(PairSpec{o.fast_label, engine_entry(EngineKind::exact).name, false}, engines, c);
      fast_lines.push_back("fast-engine " + o.fast_label + " " + o.settings);
      for (const auto& t : fd.missing) fast_lines.push_back("fast missing " + grasp_text(t));
      for (const auto& t : fd.extra) fast_lines.push_back("fast extra " + grasp_text(t));
      for (const auto& t : fd.missing_pairs) fast_lines.push_back("fast missing-pair " + grasp_text(t));
      for (const auto& t : fd.extra_pairs) fast_lines.push_back("fast extra-pair " + grasp_text(t));
      // An engine with a shadow (fast): the first decision where it and the exact conditions part.
      const EngineEntry* row = find_engine(o.fast_label);
      // Only on a list difference: a refusal (out of the double range) has no decision to name.
      if (row && row->shadow && fd.status == Answer::Status::ok && fd.any())
        fast_lines.push_back(fast_first_condition(small, o.tolerance));
    }
    std::string name;
    if (corpus) {
      const Answer& ex = engines.run(engine_entry(EngineKind::exact).name, c);
      name = corpus->add(small, f, ex.triples, ex.pairs, fast_lines);
    }
    std::lock_guard<std::mutex> lock(mu);
    if (corpus) {
      if (name.empty()) ++res.duplicates;
      else ++res.recorded, res.recorded_names.push_back(name);
    }
    if (pp && pair.strict) {
      log << "\nfuzz: DIFFERENCE " << pair.label() << " (must never differ) on case " << index << " (family "
          << g.family << ", seed " << o.seed << "): " << summary_text(f.diff, o.index_base) << "\n";
      log << "fuzz: shrunk from " << g.set.size() << " to " << small.size() << " contacts";
      if (corpus) log << (name.empty() ? " (already in the corpus)" : ", written to " + o.out_dir + "/" + name + ".json");
      log << ":\n" << canonical_json(small);
      log.flush();
    }
    return !pair.strict;
  };

  bool uses_cmd = false;
  for (const auto& p : o.pairs) uses_cmd |= p.test == "cmd" || p.ref == "cmd";
  auto one_case = [&](std::uint64_t pos) {
    const std::uint64_t index = case_index(o.shard, o.shards, pos);
    const Generated g = campaign_case(o.families, o.seed, index, o.gen);
    std::string scratch;
    if (uses_cmd) scratch = make_scratch_dir();
    std::vector<std::pair<const PairSpec*, Difference>> found;
    Contribution contrib;
    contrib.family = g.family;
    contrib.differ.assign(o.pairs.size(), false);
    contrib.failed.assign(o.pairs.size(), false);
    contrib.duplicated.assign(o.pairs.size(), false);
    contrib.tolerated.assign(o.pairs.size(), 0);
    {
      struct Cleanup {
        std::string& dir;
        ~Cleanup() { remove_tree(dir); }
      } cleanup{scratch};
      CaseContext c(g.set, scratch);
      for (std::size_t k = 0; k < o.pairs.size(); ++k) {
        checkpoint();
        Difference d = compare(o.pairs[k], engines, c);
        contrib.tolerated[k] = d.tolerated();
        contrib.duplicated[k] = !d.duplicates.empty();
        if (d.status == Answer::Status::unparsable && o.pairs[k].strict) {
          std::lock_guard<std::mutex> lock(mu);
          const std::size_t same = ++parse_failures[without_numbers(d.message)];
          if (o.max_same_parse_failures && same >= o.max_same_parse_failures && res.stopped.empty()) {
            res.stopped = std::to_string(same) + " answers of " + o.pairs[k].test +
                          " could not be read, each with the same error (the last: " + d.message + "). Expected " +
                          (o.expected_output.empty() ? std::string("a grasp list") : o.expected_output);
            halt = true;
          }
        }
        if (!d.any()) continue;
        contrib.differ[k] = true;
        contrib.failed[k] = d.status != Answer::Status::ok;
        found.emplace_back(&o.pairs[k], std::move(d));
      }
    }
    for (const auto& [p, d] : found)
      if (finding(g, index, p, d)) contrib.recorded.emplace_back(p->label(), g.family);
    if (found.empty() && o.keep_per_family && finding(g, index, nullptr, Difference{}))
      contrib.recorded.emplace_back("", g.family);
    std::lock_guard<std::mutex> lock(mu);
    for (std::size_t k = 0; k < o.pairs.size(); ++k)
      if (contrib.differ[k] && o.pairs[k].strict) res.strict_failed = true;
    fold(pos, std::move(contrib));
  };

  auto worker = [&]() {
    // MPFR keeps per-thread caches and an mpz pool (decimal margins in notes use it): free them
    // before the thread ends, or they leak with its thread-local storage.
    struct FreeMpfrCaches {
      ~FreeMpfrCaches() { mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE); }
    } free_caches;
    try {
      for (;;) {
        if (must_stop()) return;
        const std::uint64_t pos = next_pos.fetch_add(1);
        if (pos >= limit_pos) return;
        one_case(pos);
      }
    } catch (const Abandoned&) {
      // cut short: not counted, runs again on --resume
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!error) error = std::current_exception();
      halt = true;
    }
  };

  const unsigned jobs = std::max(1u, o.jobs);
  std::vector<std::thread> threads;
  for (unsigned k = 0; k < jobs; ++k) threads.emplace_back(worker);

  const bool tty = ::isatty(2);
  auto last_state = Clock::now(), last_progress = Clock::now();
  auto save_state = [&]() {
    if (state_path.empty()) return;
    std::string text;
    {
      std::lock_guard<std::mutex> lock(mu);
      text = state_text(o, st);
    }
    write_file_atomic(state_path, text);
  };
  auto progress_line = [&](bool final) {
    std::lock_guard<std::mutex> lock(mu);
    const double el = std::chrono::duration<double>(Clock::now() - t0).count();
    char head[160];
    std::snprintf(head, sizeof head, "fuzz: %llu cases, %.0f cases/s", static_cast<unsigned long long>(st.cases),
                  el > 0 ? static_cast<double>(st.cases - cases_before) / el : 0.0);
    std::string line = head;
    for (const auto& p : o.pairs) line += ", " + p.label() + " differ " + std::to_string(st.pairs[p.label()].differ);
    if (tty) log << "\r" << line << "   " << (final ? "\n" : "");
    else log << line << "\n";
    log.flush();
  };
  for (;;) {
    bool running;
    {
      std::lock_guard<std::mutex> lock(mu);
      running = st.next < limit_pos && !(error && halt.load());
    }
    if (o.stop && o.stop->load()) halt = true, res.interrupted = true;
    if (timed && Clock::now() >= deadline) halt = true, res.deadline = true;
    if (halt || !running) break;
    auto nap = std::chrono::milliseconds(10);  // the deadline is honoured to about this
    std::this_thread::sleep_for(nap);
    const auto now = Clock::now();
    try {
      if (now - last_state > std::chrono::seconds(1)) save_state(), last_state = now;
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!error) error = std::current_exception();
      halt = true;
    }
    if (o.progress && now - last_progress > std::chrono::seconds(tty ? 1 : 10)) {
      progress_line(false);
      last_progress = now;
    }
  }
  halt = true;
  for (auto& t : threads) t.join();
  try {
    save_state();
  } catch (...) {
    if (!error) error = std::current_exception();  // (the last good state file stays)
  }
  if (error) std::rethrow_exception(error);
  if (o.progress) progress_line(true);
  res.next = st.next;
  res.cases = st.cases;
  res.cases_this_run = st.cases - cases_before;
  res.pairs = st.pairs;
  res.by_family = st.by_family;
  res.family_cases = st.family_cases;
  res.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  // Strict differences of earlier runs (resumed) count too.
  for (const auto& p : o.pairs)
    if (p.strict && st.pairs[p.label()].differ > 0) res.strict_failed = true;
  return res;
}

}  // namespace exactgrasp::fuzz
