// Enumeration runs (exact/enumeration.hpp, verify/grasp_writer.hpp): the output encoders against a
// plain reference, threads and shards against the one-thread engine, byte for byte, on every
// generator family, and the shard cuts' cover and balance; the engine's stats summed and printed
// (engine/stats.hpp).
#include <doctest/doctest.h>

#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/fast/fast_engine.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/grasp_writer.hpp"

using namespace exactgrasp;

namespace {

using Triples = std::vector<std::array<std::uint32_t, 3>>;

// The reference encodings, written plainly.
std::string text_of(const Triples& t, std::uint32_t base) {
  std::string s;
  for (const auto& g : t)
    s += std::to_string(g[0] + base) + " " + std::to_string(g[1] + base) + " " + std::to_string(g[2] + base) + "\n";
  return s;
}
std::string bin_of(const Triples& t, std::uint32_t base) {
  std::string s;
  for (const auto& g : t)
    for (auto v : g)
      for (int b = 0; b < 4; ++b) s.push_back(static_cast<char>(((v + base) >> (8 * b)) & 0xff));
  return s;
}

Triples one_thread(const ContactSet& set) {
  Triples t;
  exact_fc_triples(WrenchTable(set), [&](auto i, auto j, auto k) { t.push_back({i, j, k}); });
  return t;
}

// The bytes of an exact run with `threads` threads over `range` (end 0: all).
std::string run(const WrenchTable& table, unsigned threads, GraspFormat f, AnchorRange range = {},
                std::uint64_t* count = nullptr, EngineStats* stats = nullptr) {
  auto sink = make_triple_sink(f, static_cast<std::uint32_t>(table.contacts()), 0);
  std::string out;
  EnumerationOptions opt;
  opt.anchors = range;
  opt.flush_bytes = 100;  // flush often: the buffering must not change the bytes
  const std::uint64_t k = exact_enumerate(table, threads, *sink, [&](std::string_view b) { out += b; }, opt, stats);
  if (count) *count = k;
  return out;
}

}  // namespace

TEST_CASE("text and binary sinks encode words and runs exactly as plain formatting does") {
  fuzz::Rng rng(14);
  for (std::uint32_t base : {0u, 1u}) {
    for (std::uint32_t n : {3u, 10u, 100u, 1000u, 123457u}) {
      CAPTURE(n);
      auto text = make_triple_sink(GraspFormat::kText, n, base);
      auto bin = make_triple_sink(GraspFormat::kBin, n, base);
      auto count = make_triple_sink(GraspFormat::kCount, n, base);
      Triples want;
      for (std::uint32_t i = 0; i + 2 < n && i < 40; i += 1 + static_cast<std::uint32_t>(rng.below(5))) {
        for (std::uint32_t j = i + 1; j + 1 < n && j < i + 30; j += 1 + static_cast<std::uint32_t>(rng.below(7))) {
          const int how = static_cast<int>(rng.below(3));
          if (how == 0) {  // a run j+1 .. end
            const std::uint32_t k1 = std::min<std::uint32_t>(n, j + 1 + static_cast<std::uint32_t>(rng.below(150)));
            for (auto* s : {text.get(), bin.get(), count.get()}) s->range(i, j, j + 1, k1);
            for (std::uint32_t k = j + 1; k < k1; ++k) want.push_back({i, j, k});
          } else if (how == 1) {  // a word (bits above j only)
            const std::uint32_t base_k = 64 * ((j + 1) / 64);
            std::uint64_t mask = rng.next() & rng.next();
            mask &= ~std::uint64_t{0} << ((j + 1) % 64);
            std::uint64_t keep = 0;
            for (int b = 0; b < 64; ++b)
              if ((mask >> b & 1) && base_k + static_cast<std::uint32_t>(b) < n) keep |= std::uint64_t{1} << b;
            for (auto* s : {text.get(), bin.get(), count.get()}) s->word(i, j, base_k, keep);
            for (int b = 0; b < 64; ++b)
              if (keep >> b & 1) want.push_back({i, j, base_k + static_cast<std::uint32_t>(b)});
          } else if (j + 1 < n) {  // a single triple
            for (auto* s : {text.get(), bin.get(), count.get()}) s->triple(i, j, n - 1);
            want.push_back({i, j, n - 1});
          }
        }
      }
      CHECK(text->bytes == text_of(want, base));
      CHECK(bin->bytes == bin_of(want, base));
      CHECK(count->bytes.empty());
      CHECK(text->triples == want.size());
      CHECK(bin->triples == want.size());
      CHECK(count->triples == want.size());
    }
  }
}

TEST_CASE("headers: bin names arity and n; npy is 128 bytes, version 1.0, with the shape") {
  const std::string b = grasp_header(GraspFormat::kBin, 3, 1000, 0);
  REQUIRE(b.size() == 16);
  CHECK(b.substr(0, 8) == "EXGRASP1");
  CHECK(static_cast<unsigned char>(b[8]) == 3);
  CHECK(static_cast<unsigned char>(b[12]) == (1000 & 0xff));
  CHECK(static_cast<unsigned char>(b[13]) == (1000 >> 8));
  for (std::uint64_t k : {std::uint64_t{0}, std::uint64_t{7}, ~std::uint64_t{0}}) {
    const std::string h = grasp_header(GraspFormat::kNpy, 3, 10, k);
    REQUIRE(h.size() == 128);
    CHECK(h.substr(0, 8) == std::string("\x93NUMPY\x01\x00", 8));
    CHECK(static_cast<unsigned char>(h[8]) + 256 * static_cast<unsigned char>(h[9]) == 118);
    CHECK(h.find("'shape': (" + std::to_string(k) + ", 3)") != std::string::npos);
    CHECK(h.back() == '\n');
  }
  CHECK(grasp_header(GraspFormat::kText, 3, 10, 5).empty());
}

TEST_CASE("threads give the one-thread engine's bytes on every generator family") {
  fuzz::GenOptions go;
  go.min_n = 6, go.max_n = 14;
  fuzz::Rng rng(41);
  std::size_t sets = 0, nonempty = 0;
  for (const auto& fam : fuzz::families()) {
    for (int rep = 0; rep < 3; ++rep) {
      const fuzz::Generated g = fuzz::generate(fam, rng, go);
      CAPTURE(fam.name);
      const WrenchTable table(g.set);
      const Triples want = one_thread(g.set);
      nonempty += !want.empty();
      ++sets;
      for (unsigned threads : {1u, 2u, 3u, 7u}) {
        CAPTURE(threads);
        std::uint64_t k = 0;
        CHECK(run(table, threads, GraspFormat::kText, {}, &k) == text_of(want, 0));
        CHECK(k == want.size());
        CHECK(run(table, threads, GraspFormat::kBin) == bin_of(want, 0));
      }
      // The fast engine with threads: the same bytes as its own one-thread run.
      auto sink1 = make_triple_sink(GraspFormat::kText, static_cast<std::uint32_t>(g.set.size()), 0);
      auto sink3 = sink1->fresh();
      std::string a, b;
      fast::fast_enumerate(g.set, 1e-12, 1, *sink1, [&](std::string_view v) { a += v; }, {});
      fast::fast_enumerate(g.set, 1e-12, 3, *sink3, [&](std::string_view v) { b += v; }, {});
      CHECK(a == b);
    }
  }
  CHECK(sets >= 3 * 20);
  CHECK(nonempty * 2 > sets);  // the comparison is about real output
}

TEST_CASE("stats of a threaded run add up to the one-thread run's") {
  const ContactSet set = fuzz::grid_rectangle(3, 2, 4, Q(1, 2));
  const WrenchTable table(set);
  EngineStats s1, s2;
  run(table, 1, GraspFormat::kCount, {}, nullptr, &s1);
  run(table, 2, GraspFormat::kCount, {}, nullptr, &s2);
  CHECK(s1.triples == s2.triples);
  CHECK(s1.pairs == s2.pairs);
  CHECK(s1.candidates == s2.candidates);
  CHECK(s1.tested == s2.tested);
  for (unsigned k = 0; k < EngineStats::kSources; ++k) {
    CHECK(s1.proposed[k] == s2.proposed[k]);
    CHECK(s1.found[k] == s2.found[k]);
    CHECK(s1.only[k] == s2.only[k]);
  }
  CHECK(s1.b_row_evaluations == s2.b_row_evaluations);
  for (unsigned c = 0; c < static_cast<unsigned>(Condition::kCount); ++c) CHECK(s1.b_evaluations[c] == s2.b_evaluations[c]);
  CHECK(s2.b_evaluations[static_cast<unsigned>(Condition::kA1)] > 0);
}

TEST_CASE("shards: consecutive, covering every anchor once, about equal cost, and concatenating") {
  for (std::uint32_t n : {0u, 1u, 2u, 3u, 5u, 64u, 1000u, 4001u}) {
    for (std::uint32_t N : {1u, 2u, 3u, 7u, 16u, 5000u}) {
      CAPTURE(n);
      CAPTURE(N);
      std::uint32_t at = 0;
      std::uint64_t worst = 0, total = 0, biggest = 0;
      for (std::uint32_t a = 0; a < n; ++a) total += anchor_cost(n, a), biggest = std::max(biggest, anchor_cost(n, a));
      for (std::uint32_t k = 0; k < N; ++k) {
        const AnchorRange r = shard_anchors(n, k, N);
        REQUIRE(r.begin == at);
        REQUIRE(r.end >= r.begin);
        std::uint64_t c = 0;
        for (std::uint32_t a = r.begin; a < r.end; ++a) c += anchor_cost(n, a);
        worst = std::max(worst, c);
        at = r.end;
      }
      CHECK(at == n);
      // No shard exceeds its share by more than one anchor's cost.
      CHECK(worst <= total / N + biggest + 1);
    }
  }
  // The concatenation of shard outputs is the whole output.
  const ContactSet set = fuzz::grid_rectangle(3, 2, 3, Q(1));
  const WrenchTable table(set);
  const std::string whole = run(table, 1, GraspFormat::kText);
  REQUIRE(!whole.empty());
  for (std::uint32_t N : {2u, 3u, 5u}) {
    std::string cat;
    for (std::uint32_t k = 0; k < N; ++k) cat += run(table, 2, GraspFormat::kText, shard_anchors(static_cast<std::uint32_t>(set.size()), k, N));
    CHECK(cat == whole);
  }
}

TEST_CASE("a failing write stops every thread and reaches the caller") {
  const ContactSet set = fuzz::grid_rectangle(3, 2, 3, Q(1));
  const WrenchTable table(set);
  for (unsigned threads : {1u, 2u, 4u}) {
    auto sink = make_triple_sink(GraspFormat::kText, static_cast<std::uint32_t>(set.size()), 0);
    int calls = 0;
    EnumerationOptions opt;
    opt.flush_bytes = 1;
    CHECK_THROWS_AS(exact_enumerate(table, threads, *sink,
                                    [&](std::string_view) {
                                      if (++calls == 3) throw std::runtime_error("disk full");
                                    },
                                    opt),
                    std::runtime_error);
    CHECK(calls == 3);
  }
}

namespace {
// The engine's --stats lines as cli/cmd_enumerate.cpp printed them before engine/stats.hpp
// generated them (the contract of docs/formats.md, kept byte for byte).
std::string old_stats_text(const EngineStats& s) {
  std::string out;
  char buf[1024];
  auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  std::snprintf(buf, sizeof buf,
                "stats: FC triples %llu, FC pairs %llu, candidate triples %llu (tested exactly %llu, rejected %llu), "
                "anchors without frame %llu, later contacts inside an anchor's cone left out %llu\n",
                u(s.triples), u(s.pairs), u(s.candidates), u(s.tested), u(s.rejected), u(s.anchors_without_frame),
                u(s.inside_anchor));
  out += buf;
  std::snprintf(buf, sizeof buf, "stats: %-46s %12s %12s %12s\n", "case", "proposed", "found", "only it");
  out += buf;
  for (unsigned k = 0; k < EngineStats::kSources; ++k) {
    std::snprintf(buf, sizeof buf, "stats: %-46s %12llu %12llu %12llu\n", EngineStats::kSourceNames[k], u(s.proposed[k]),
                  u(s.found[k]), u(s.only[k]));
    out += buf;
  }
  std::snprintf(buf, sizeof buf,
                "stats: (b): source %.3f s, its exact tests %.3f s; row evaluations %llu, exact tests of (b)-only "
                "candidates %llu (rejected %llu), rows refusing an arc's wrench %llu, contacts whose A.1 row disagrees "
                "with the split %llu\n",
                s.seconds_case_b, s.seconds_b_tests, u(s.b_row_evaluations), u(s.b_tested), u(s.b_rejected),
                u(s.b_arc_row_mismatch), u(s.b_a1_row_mismatch));
  out += buf;
  out += "stats: (b) row evaluations by condition:";
  for (unsigned c = 0; c < static_cast<unsigned>(Condition::kCount); ++c)
    if (s.b_evaluations[c]) {
      std::snprintf(buf, sizeof buf, " %s %llu;", kConditionNames[c], u(s.b_evaluations[c]));
      out += buf;
    }
  out += "\n";
  std::snprintf(buf, sizeof buf, "stats: time: pairs %.3f s, triples %.3f s; (c) sweep looked at %llu wrenches\n",
                s.seconds_pairs, s.seconds_triples, u(s.wedge_scanned));
  out += buf;
  std::snprintf(buf, sizeof buf,
                "stats: (c) by halfplane range reporting: anchors %llu, arcs %llu (abandoned for the scan %llu), "
                "orientations %llu\n",
                u(s.c_tree_anchors), u(s.c_tree_queries), u(s.c_tree_abandoned), u(s.c_tree_work));
  out += buf;
  std::snprintf(buf, sizeof buf,
                "stats: triples by phase: (b) and angular order %.3f s, (a) crossings %.3f s, (c) sweeps %.3f s, rows "
                "(exact tests, output) %.3f s\n",
                s.seconds_order, s.seconds_crossings, s.seconds_cones, s.seconds_rows);
  out += buf;
  return out;
}

// Every counter a different value (counts 1001, 1002, …; times 1.125, 2.125, …; per source and
// condition 7·k + 1, …; one condition left 0, as --stats leaves it out).
EngineStats distinct_stats() {
  EngineStats s;
  std::uint64_t next = 1000;
  double t = 0.125;
#define EXACTGRASP_X(type, name, line, summed, before, after) \
  if constexpr (std::is_same_v<type, double>) s.name = static_cast<type>(t += 1); else s.name = static_cast<type>(++next);
  EXACTGRASP_ENGINE_STATS(EXACTGRASP_X)
#undef EXACTGRASP_X
  for (unsigned k = 0; k < EngineStats::kSources; ++k) s.proposed[k] = 7 * k + 1, s.found[k] = 7 * k + 2, s.only[k] = 7 * k + 3;
  for (unsigned c = 1; c < static_cast<unsigned>(Condition::kCount); ++c) s.b_evaluations[c] = 100 + c;
  return s;
}
}  // namespace

TEST_CASE("--stats text and add_stats are generated from engine/stats.hpp's one list of counters") {
  const EngineStats s = distinct_stats();
  CHECK(stats_text(s) == old_stats_text(s));
  CHECK(stats_text(EngineStats{}) == old_stats_text(EngineStats{}));
  // Every printed counter appears in the text (the ones with line 0 are not printed).
  const std::string text = stats_text(s);
  CHECK(text.find("1001") != std::string::npos);
  CHECK(text.find(std::to_string(s.pair_candidates)) == std::string::npos);
  // add_stats sums every counter except the FC pairs' (the first engine's, the others copy them).
  EngineStats sum = s;
  add_stats(sum, s);
  CHECK(sum.pairs == s.pairs);
  CHECK(sum.pair_candidates == s.pair_candidates);
  CHECK(sum.seconds_pairs == s.seconds_pairs);
  CHECK(sum.triples == 2 * s.triples);
  CHECK(sum.inside_anchor == 2 * s.inside_anchor);
  CHECK(sum.c_tree_work == 2 * s.c_tree_work);
  CHECK(sum.seconds_rows == 2 * s.seconds_rows);
  CHECK(sum.b_a1_row_mismatch == 2 * s.b_a1_row_mismatch);
  for (unsigned k = 0; k < EngineStats::kSources; ++k) {
    CHECK(sum.proposed[k] == 2 * s.proposed[k]);
    CHECK(sum.only[k] == 2 * s.only[k]);
  }
  CHECK(sum.b_evaluations[1] == 2 * s.b_evaluations[1]);
}
