// The differential runner, the shrinker, the corpus and campaigns: a planted bug is found,
// reported as a strict failure, shrunk to a minimal case and written once; sharding partitions
// the cases; an interrupted campaign resumes without losing or repeating work; outside commands
// that crash, hang or print garbage are findings.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fuzz/campaign.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/engines.hpp"
#include "exactgrasp/fuzz/shrink.hpp"

using namespace exactgrasp;
using namespace exactgrasp::fuzz;

namespace {

bool sanitized() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#else
  return std::getenv("EXACTGRASP_SANITIZED") != nullptr;
#endif
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// The exact engine with a planted bug: it drops every FC triple with a contact at x >= 2.
Answer buggy(CaseContext& c) {
  Answer a;
  for (const auto& t : exact_triples(c.table())) {
    bool drop = false;
    for (auto k : t) drop |= c.set().contacts[k].p.x >= 2;
    if (!drop) a.triples.push_back(t);
  }
  return a;
}

struct TempDir {
  std::string path = make_scratch_dir();
  ~TempDir() { remove_tree(path); }
};

CampaignOptions quiet(std::uint64_t runs) {
  CampaignOptions o;
  o.runs = runs;
  o.progress = false;
  return o;
}

}  // namespace

TEST_CASE("exact and brute never differ on a campaign over every family") {
  Engines e = all_engines();
  CampaignOptions o = quiet(sanitized() ? 400 : 3000);
  o.pairs = parse_pairs("exact:brute,double-brute:brute", e);
  o.jobs = 2;
  std::ostringstream log;
  const CampaignResult r = run_campaign(o, e, log);
  CHECK(r.cases == o.runs);
  CHECK(r.pairs.at("exact:brute").differ == 0);
  CHECK(r.pairs.at("exact:brute").cases == o.runs);
  CHECK_FALSE(r.strict_failed);
  CHECK(r.family_cases.size() == families().size());
  // The double brute force is wrong somewhere on degenerate input: the runner sees it.
  CHECK(r.pairs.at("double-brute:brute").differ > 0);
  CHECK(log.str().empty());
}

TEST_CASE("parse_pairs: strictness and errors") {
  Engines e = all_engines();
  e.add("cmd", [](CaseContext&) { return Answer{}; }, false);
  const auto p = parse_pairs("exact:brute,fast:exact,cmd:exact,brute:double-brute", e);
  REQUIRE(p.size() == 4);
  CHECK(p[0].strict);
  CHECK_FALSE(p[1].strict);
  CHECK(p[2].strict);
  CHECK_FALSE(p[3].strict);
  CHECK_THROWS_AS(parse_pairs("exact", e), std::invalid_argument);
  CHECK_THROWS_AS(parse_pairs("exact:nope", e), std::invalid_argument);
  CHECK_THROWS_AS(parse_pairs("exact:exact", e), std::invalid_argument);
  CHECK_THROWS_AS(parse_pairs("exact:brute,", e), std::invalid_argument);
}

TEST_CASE("simpler_numbers: small integers, then convergents, shortest first") {
  const auto c = simpler_numbers(Q(355, 113));
  REQUIRE(c.size() >= 4);
  CHECK(c[0] == 0);
  CHECK(c[1] == 1);
  CHECK(c[2] == 3);
  CHECK(std::find(c.begin(), c.end(), Q(22, 7)) != c.end());
  CHECK(std::find(c.begin(), c.end(), Q(355, 113)) == c.end());
  const auto n = simpler_numbers(Q(-7, 2));
  CHECK(n[0] == 0);
  CHECK(n[1] == -1);
  CHECK(n[2] == -3);
  CHECK(std::find(n.begin(), n.end(), Q(-4)) != n.end());
}

TEST_CASE("a planted bug is found, shrunk to a minimal case, written once, and fails the campaign") {
  Engines e = all_engines();
  e.add("buggy", buggy, true);  // claims to be exact: buggy:brute must never differ
  TempDir dir;
  CampaignOptions o = quiet(60);
  o.pairs = parse_pairs("buggy:brute", e);
  o.families = {find_family("rectangle"), find_family("a1")};
  o.out_dir = dir.path;
  o.shrink_budget = sanitized() ? 300 : 2000;
  std::ostringstream log;
  const CampaignResult r = run_campaign(o, e, log);
  CHECK(r.strict_failed);
  CHECK(r.pairs.at("buggy:brute").differ > 0);
  CHECK(r.recorded > 0);
  CHECK(log.str().find("DIFFERENCE buggy:brute") != std::string::npos);
  const auto cases = corpus_cases(dir.path);
  REQUIRE(!cases.empty());
  // At most one case per difference (deduplicated).
  CHECK(cases.size() <= r.pairs.at("buggy:brute").differ);
  for (const auto& name : cases) {
    CAPTURE(name);
    const std::string base = dir.path + "/" + name;
    const ContactSet s = read_contact_file(base + ".json");
    // Minimal: one FC triple needs three contacts.
    CHECK(s.size() == 3);
    CaseContext c(s);
    CHECK(compare(o.pairs[0], e, c).any());
    // 1-minimal: dropping any contact, or simplifying any number further, loses the bug.
    for (std::size_t k = 0; k < s.size(); ++k) {
      ContactSet t = s;
      t.contacts.erase(t.contacts.begin() + static_cast<std::ptrdiff_t>(k));
      CaseContext ct(t);
      CHECK_FALSE(compare(o.pairs[0], e, ct).any());
    }
    for (std::size_t k = 0; k < s.size(); ++k) {
      const Q x = s.contacts[k].p.x;
      for (const Q& y : simpler_numbers(x)) {
        if (!(y.get_den() < x.get_den() || (y.get_den() == x.get_den() && abs(y.get_num()) < abs(x.get_num())))) continue;
        ContactSet t = s;
        t.contacts[k].p.x = y;
        CaseContext ct(t);
        CHECK_FALSE(compare(o.pairs[0], e, ct).any());
      }
    }
    // The expected grasp list is the exact one, canonical; the note names the pair and the miss.
    CHECK(slurp(base + ".triples") == format_triples(exact_triples(WrenchTable(s))));
    CHECK(slurp(base + ".pairs") == format_pairs(exact_pairs(WrenchTable(s))));
    const std::string note = slurp(base + ".note");
    CHECK(note.find("engines buggy:brute") != std::string::npos);
    CHECK(note.find("\nmissing ") != std::string::npos);
    CHECK(note.find("explain missing") != std::string::npos);
    CHECK(note.find("fast-engine fast") != std::string::npos);
    // The name is FAMILY-HASH of the canonical JSON.
    CHECK(name.substr(name.size() - 16) == hex16(content_hash(slurp(base + ".json"))));
  }
  // A rerun (fresh state) deduplicates: nothing new.
  o.resume = false;
  std::ostringstream log2;
  const CampaignResult r2 = run_campaign(o, e, log2);
  CHECK(r2.recorded == 0);
  CHECK(r2.duplicates > 0);
  CHECK(corpus_cases(dir.path).size() == cases.size());
}

TEST_CASE("shards partition the cases of a campaign") {
  std::mutex mu;
  std::multiset<std::string> seen;
  Engines e;
  e.add("record",
        [&](CaseContext& c) {
          std::lock_guard<std::mutex> lock(mu);
          seen.insert(canonical_json(c.set()));
          return Answer{};
        },
        true);
  e.add("none", [](CaseContext&) { return Answer{}; }, true);
  CampaignOptions o = quiet(101);
  o.pairs = parse_pairs("record:none", e);
  std::ostringstream log;
  run_campaign(o, e, log);
  const std::multiset<std::string> whole = seen;
  REQUIRE(whole.size() == 101);
  seen.clear();
  std::uint64_t total = 0;
  for (unsigned k = 0; k < 3; ++k) {
    o.shard = k;
    o.shards = 3;
    o.jobs = 2;
    total += run_campaign(o, e, log).cases;
  }
  CHECK(total == 101);
  CHECK(seen == whole);
  o.shard = 3;
  CHECK_THROWS(run_campaign(o, e, log));
}

TEST_CASE("an interrupted campaign resumes from its state file, losing nothing") {
  TempDir dir;
  std::atomic<bool> stop{false};
  std::mutex mu;
  std::multiset<std::string> seen;
  std::atomic<int> calls{0};
  Engines e;
  e.add("record",
        [&](CaseContext& c) {
          {
            std::lock_guard<std::mutex> lock(mu);
            seen.insert(canonical_json(c.set()));
          }
          if (++calls == 40) stop = true;  // "Ctrl-C" after 40 cases
          Answer a;
          if (c.set().size() == 5) a.triples.push_back({0, 1, 2});  // a finding on some cases
          return a;
        },
        true);
  e.add("none", [](CaseContext&) { return Answer{}; }, true);
  CampaignOptions o = quiet(120);
  o.pairs = parse_pairs("record:none", e);
  o.out_dir = dir.path;
  o.stop = &stop;
  o.shrink = false;
  o.jobs = 2;
  o.fast_label = "";
  std::ostringstream log;
  const CampaignResult r1 = run_campaign(o, e, log);
  CHECK(r1.interrupted);
  CHECK(r1.cases < 120);
  CHECK(r1.next >= 10);
  CHECK(r1.next < 120);
  CHECK(state_file_name(o).rfind("state-", 0) == 0);
  CHECK(state_file_name(o).find("-0-of-1") != std::string::npos);
  const std::string state = slurp(dir.path + "/" + state_file_name(o));
  CHECK(state.find("next " + std::to_string(r1.next)) != std::string::npos);
  const auto found1 = corpus_cases(dir.path);
  stop = false;
  calls = -1000000;
  const CampaignResult r2 = run_campaign(o, e, log);
  CHECK_FALSE(r2.interrupted);
  CHECK(r2.first == r1.next);
  CHECK(r2.next == 120);
  CHECK(r2.cases >= 120);            // cases done after the low-water mark may run twice
  CHECK(r2.cases <= 120 + o.jobs);
  // Every case ran at least once across the two runs.
  std::set<std::string> distinct(seen.begin(), seen.end());
  o.out_dir.clear();
  o.stop = nullptr;
  seen.clear();
  run_campaign(o, e, log);
  CHECK(std::set<std::string>(seen.begin(), seen.end()) == distinct);
  // Findings of the first run are still there, and the total matches a run without interruption.
  for (const auto& n : found1) CHECK(std::find(corpus_cases(dir.path).begin(), corpus_cases(dir.path).end(), n) != corpus_cases(dir.path).end());
  // Another campaign in the same directory has its own state: it starts at 0.
  o.out_dir = dir.path;
  o.seed = 99;
  o.runs = 10;
  CHECK(state_file_name(o) != state_file_name(CampaignOptions{}));
  CHECK(run_campaign(o, e, log).first == 0);
}

TEST_CASE("outside commands: agreement, crash, timeout, unparsable output") {
  const std::string bin = EXACTGRASP_BINARY;
  Engines e = all_engines();
  const fuzz::GenOptions g;
  auto run = [&](const std::string& cmd, double timeout, std::uint64_t index) {
    e.add("cmd", command_engine(cmd, timeout), false);
    const Generated c = campaign_case({}, 3, index, g);
    const std::string scratch = make_scratch_dir();
    CaseContext ctx(c.set, scratch);
    const fuzz::Difference d = compare(parse_pairs("cmd:exact", e)[0], e, ctx);
    remove_tree(scratch);
    return d;
  };
  for (std::uint64_t i = 0; i < (sanitized() ? 2u : 4u); ++i) {
    CHECK_FALSE(run(bin + " enumerate {contacts}", 30, i).any());
    CHECK_FALSE(run(bin + " enumerate --engine brute {contacts.txt}", 30, i).any());
  }
  const fuzz::Difference crash = run("kill -SEGV $$", 10, 0);
  CHECK(crash.status == Answer::Status::failed);
  CHECK(crash.message.find("exit status 139") != std::string::npos);
  const auto t0 = std::chrono::steady_clock::now();
  const fuzz::Difference slow = run("sleep 5", 0.2, 0);
  CHECK(slow.status == Answer::Status::timeout);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(3));
  const fuzz::Difference junk = run("echo '0 1 x'", 10, 0);
  CHECK(junk.status == Answer::Status::unparsable);
  const fuzz::Difference wrong = run("echo '0 1 2'", 10, 5);
  CHECK(wrong.any());
  // A campaign against a wrong command is a strict failure, and shrinking works on it.
  e.add("cmd", command_engine("true", 10), false);
  CampaignOptions o = quiet(2);
  o.pairs = parse_pairs("cmd:exact", e);
  o.families = {find_family("a4")};
  o.shrink_budget = 12;
  std::ostringstream log;
  const CampaignResult r = run_campaign(o, e, log);
  CHECK(r.strict_failed);
  CHECK(log.str().find("DIFFERENCE cmd:exact") != std::string::npos);
}

TEST_CASE("corpus files are written atomically and canonically") {
  TempDir dir;
  Corpus c(dir.path + "/sub/dir");
  const Generated g = campaign_case({}, 1, 3, GenOptions{});
  Finding f;
  f.family = g.family;
  const std::string name = c.add(g.set, f, {}, {}, {});
  CHECK(!name.empty());
  CHECK(c.add(g.set, f, {}, {}, {}).empty());  // the same set again: a duplicate
  Corpus again(dir.path + "/sub/dir");         // and across runs
  CHECK(again.add(g.set, f, {}, {}, {}).empty());
  const auto names = corpus_cases(dir.path + "/sub/dir");
  REQUIRE(names.size() == 1);
  // Nothing but the four files.
  std::size_t files = 0;
  for (const char* ext : {".json", ".triples", ".pairs", ".note"})
    files += std::ifstream(dir.path + "/sub/dir/" + name + ext).good();
  CHECK(files == 4);
}


TEST_CASE("@anchors engines: the sampled anchors' triples of the whole run; at n ~ 1000 they agree, the tree built") {
  using namespace exactgrasp;
  // sampled_anchors: 0, n/4, n/2, 3(n/4), n − 3, each at most once, each with two later contacts.
  CHECK(fuzz::sampled_anchors(2).empty());
  CHECK(fuzz::sampled_anchors(3) == std::vector<std::uint32_t>{0});
  CHECK(fuzz::sampled_anchors(4) == std::vector<std::uint32_t>{0, 1});
  CHECK(fuzz::sampled_anchors(1000) == std::vector<std::uint32_t>{0, 250, 500, 750, 997});
  const fuzz::Engines engines = fuzz::all_engines();
  // Small sets of every family: each @anchors engine = the brute force's triples whose smallest
  // index is a sampled anchor (so a difference between two of them is one of the engines').
  std::size_t compared = 0, triples = 0;
  fuzz::GenOptions small;
  small.min_n = 8, small.max_n = 20;
  for (const auto& fam : fuzz::families()) {
    CAPTURE(fam.name);
    fuzz::Rng rng(4242);
    const fuzz::Generated g = fuzz::generate(fam, rng, small);
    fuzz::CaseContext c(g.set);
    const auto anchors = fuzz::sampled_anchors(static_cast<std::uint32_t>(g.set.size()));
    std::vector<fuzz::Triple> want;
    for (const auto& t : engines.run("brute", c).triples)
      if (std::find(anchors.begin(), anchors.end(), t[0]) != anchors.end()) want.push_back(t);
    for (const char* e : {"exact@anchors", "tree@anchors", "brute@anchors"}) {
      CAPTURE(e);
      CHECK(engines.run(e, c).status == fuzz::Answer::Status::ok);
      CHECK(engines.run(e, c).triples == want);
    }
    ++compared, triples += want.size();
  }
  CHECK(compared > 30);
  CHECK(triples > 100);
  // Large grid-sampled sets (many exact incidences: shared edge lines, axis normals): the three
  // agree, and the tree sweep does build the (c) structure there.
  fuzz::GenOptions large;
  large.min_n = large.max_n = sanitized() ? 300 : 1000;
  for (const char* name : {"rectangle", "lshape"}) {
    CAPTURE(name);
    fuzz::Rng rng(99);
    const fuzz::Generated g = fuzz::generate(*fuzz::find_family(name), rng, large);
    REQUIRE(g.set.size() == large.max_n);
    fuzz::CaseContext c(g.set);
    const auto& ref = engines.run("brute@anchors", c).triples;
    CHECK(!ref.empty());
    CHECK(engines.run("exact@anchors", c).triples == ref);
    CHECK(engines.run("tree@anchors", c).triples == ref);
    EngineStats st;
    EnumerationOptions opt;
    opt.anchors = AnchorRange{0, 1};
    opt.c_sweep = CSweepMode::tree;
    auto sink = make_triple_sink(GraspFormat::kCount, static_cast<std::uint32_t>(g.set.size()), 0);
    exact_enumerate(c.table(), 1, *sink, [](std::string_view) {}, opt, &st);
    CHECK(st.c_tree_anchors == 1);
    CHECK(st.c_tree_queries > 0);
  }
}
