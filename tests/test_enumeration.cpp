// Enumeration runs (exact/enumeration.hpp, verify/grasp_writer.hpp): the output encoders against a
// plain reference, threads and shards against the one-thread engine, byte for byte, on every
// generator family, and the shard cuts' cover and balance.
#include <doctest/doctest.h>

#include <map>
#include <set>
#include <stdexcept>
#include <string>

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
