// The fast engine, its shadow (exact decisions alongside), and --as-double rounding.
#include <doctest/doctest.h>

#include <cfloat>

#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fast/fast_engine.hpp"
#include "exactgrasp/fast/shadow.hpp"
#include "exactgrasp/fuzz/differential.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace exactgrasp;

namespace {

std::size_t decision(Decision d) { return static_cast<std::size_t>(d); }

ContactSet generic_set(std::uint64_t seed, int n) {
  fuzz::Rng rng(seed);
  ContactSet s;
  for (int k = 0; k < n; ++k)
    s.contacts.push_back(contact_from_normal({Q(rng.between(-999, 999), 997), Q(rng.between(-999, 999), 991)},
                                             {Q(rng.between(-99, 99), 7), Q(2 * rng.between(-49, 49) + 1, 5)}, Q(rng.between(1, 30), 10)));
  return s;
}

// Contact 0's left edge (slope 1/3 from (0.1, 0.1)) passes exactly through contact 1 at (0.4, 0.2):
// the A.1 incidence a = −w_0l ∈ span(F_1). Decimal input: the doubles do not see the zero.
ContactSet edge_through_contact(const Q& dy) {
  return read_contacts("0.1 0.1 1 0 1/3\n0.4 " + Q(Q(1, 5) + dy).get_str() + " -1 0 1/2\n0.25 0.5 0 -1 1/2\n0.3 -0.2 0 1 1/2\n",
                       "a1.txt");
}

}  // namespace

TEST_CASE("nearest_double: exactly on each rounding boundary and one tiny step off it") {
  bool over = false;
  CHECK(nearest_double(Q(1, 10), &over) == Q(0.1));
  CHECK_FALSE(over);
  const Q two53(mpz_class(1) << 53), tiny(1, mpz_class(1) << 200);
  const Q tie = 1 + 1 / two53;  // exactly halfway between 1 and 1 + 2^-52
  CHECK(nearest_double(tie, &over) == 1);  // ties to even
  CHECK(nearest_double(tie + tiny, &over) == 1 + 2 / two53);
  CHECK(nearest_double(tie - tiny, &over) == 1);
  const Q tie3 = 1 + 3 / two53;  // halfway between 1 + 2^-52 and 1 + 2^-51: even is the upper one
  CHECK(nearest_double(tie3, &over) == 1 + 4 / two53);
  // Subnormals: 2^-1075 is halfway between 0 and the smallest subnormal 2^-1074.
  const Q sub(1, mpz_class(1) << 1074), half_sub(1, mpz_class(1) << 1075);
  CHECK(nearest_double(half_sub, &over) == 0);
  CHECK(nearest_double(half_sub + tiny * tiny * tiny * tiny * tiny * tiny, &over) == sub);
  CHECK(nearest_double(-3 * half_sub, &over) == -2 * sub);  // tie to even: 2 · 2^-1074
  // The top of the range: DBL_MAX stays, its half-ulp tie overflows (even is 2^1024).
  const Q max(DBL_MAX);
  CHECK(nearest_double(max, &over) == max);
  CHECK_FALSE(over);
  const Q half_ulp(mpz_class(1) << 970);
  nearest_double(max + half_ulp, &over);
  CHECK(over);
  nearest_double(max + half_ulp - tiny, &over);
  CHECK_FALSE(over);
}

TEST_CASE("--as-double reads every number rounded to its nearest double") {
  const ContactSet exact = read_contacts("0.1 0.2 1 0 1/3\n", "x.txt");
  const ContactSet dbl = read_contacts("0.1 0.2 1 0 1/3\n", "x.txt", ReadOptions{true});
  CHECK(exact.contacts[0].p.x == Q(1, 10));
  CHECK(dbl.contacts[0].p.x == Q(0.1));
  CHECK(dbl.contacts[0].p.x != Q(1, 10));
  // μ is rounded before the edges are computed: e_l = n + μ n⊥ with μ = fl(1/3).
  CHECK(dbl.contacts[0].left.y == Q(1.0 / 3.0));
  const ContactSet json = read_contacts(R"({"contacts": [{"p": [0.1, "0.2"], "n": [1, 0], "mu": "1/3"}]})", "x.json",
                                        ReadOptions{true});
  CHECK(json.contacts[0].p.y == Q(0.2));
  CHECK_THROWS_AS(read_contacts("1e400 0 1 0 0\n", "big.txt", ReadOptions{true}), InputError);
  CHECK_NOTHROW(read_contacts("1e400 0 1 0 0\n", "big.txt"));
}

TEST_CASE("fast engine and its shadow on generic sets: no disagreement, the exact answer") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const ContactSet s = generic_set(seed, 14);
    const fast::ShadowReport r = fast::run_shadow(s, fast::kDefaultTolerance, false);
    CHECK(r.disagreements == 0);
    CHECK(r.missing.empty());
    CHECK(r.extra.empty());
    CHECK(r.agree > 0);
    std::uint64_t decisions = 0;
    for (const auto& c : r.counts) decisions += c.decisions;
    CHECK(decisions > 1000);
  }
}

TEST_CASE("shadow: an anchor edge through a contact, given in decimals, is attributed to the A.1 incidence") {
  // Plain double signs (tolerance 0) miss the exact zero det[w_1l, w_1r, w_0l] = 0.
  const ContactSet s = edge_through_contact(Q(0));
  const WrenchTable t(s);
  CHECK(t.orient(2, 3, 0) == 0);  // the incidence really is exact
  const fast::ShadowReport r0 = fast::run_shadow(s, 0.0, false);
  CHECK(r0.counts[decision(Decision::kSpan)].disagreements > 0);
  bool kept_span = false;
  for (const auto& d : r0.kept) {
    CHECK(d.fast_answer != d.exact_answer);
    kept_span |= d.decision == Decision::kSpan;
  }
  CHECK(kept_span);
  // The default relative tolerance sees it as a zero: the fast engine agrees with the exact one.
  const fast::ShadowReport r12 = fast::run_shadow(s, fast::kDefaultTolerance, false);
  CHECK(r12.counts[decision(Decision::kSpan)].disagreements == 0);
  // 1e-13 off the incidence (exact rational offsets on both sides): now the tolerance is wrong.
  for (const Q& off : {Q(1, mpz_class("10000000000000")), Q(-1, mpz_class("10000000000000"))}) {
    const ContactSet p = edge_through_contact(off);
    CHECK(WrenchTable(p).orient(2, 3, 0) != 0);
    const fast::ShadowReport r = fast::run_shadow(p, fast::kDefaultTolerance, false);
    CHECK(r.counts[decision(Decision::kSpan)].disagreements > 0);
    CHECK(r.disagreements > 0);
  }
}

TEST_CASE("shadow on grid-sampled rectangles with decimal steps, mu = 1 and 1/2") {
  for (const char* mu : {"1", "1/2"}) {
    std::string text;
    // A 0.3 x 0.3 box sampled every 0.1 (not representable in binary).
    const char* xs[] = {"0.1", "0.2"};
    for (const char* x : xs) text += std::string(x) + " 0 0 1 " + mu + "\n" + x + " 0.3 0 -1 " + mu + "\n";
    for (const char* y : xs) text += std::string("0 ") + y + " 1 0 " + mu + "\n0.3 " + y + " -1 0 " + mu + "\n";
    const ContactSet s = read_contacts(text, "box.txt");
    const fast::ShadowReport raw = fast::run_shadow(s, 0.0, false);
    // Every disagreement the shadow keeps is a genuine one, in a named decision.
    for (const auto& d : raw.kept) {
      CHECK(d.fast_answer != d.exact_answer);
      CHECK(static_cast<unsigned>(d.decision) < static_cast<unsigned>(Decision::kCount));
    }
    std::uint64_t per = 0;
    for (const auto& c : raw.counts) per += c.disagreements;
    CHECK(per == raw.disagreements);
    // If the grasp sets differ, some decision disagreed (the shadow explains every difference).
    if (!raw.missing.empty() || !raw.extra.empty()) CHECK(raw.disagreements > 0);
    // With the default tolerance the exact zeros of this grid are seen: same answer as exact.
    const fast::ShadowReport tol = fast::run_shadow(s, fast::kDefaultTolerance, false);
    CHECK(tol.missing.empty());
    CHECK(tol.extra.empty());
  }
}

TEST_CASE("fast engine = exact engine on a perturbed-free polygon; report text and JSON agree") {
  fuzz::Rng rng(9);
  const ContactSet s = fuzz::random_polygon(rng, 20, 7, Q(1, 10));
  std::vector<std::array<std::uint32_t, 3>> a, b;
  fast::fast_fc_triples(s, fast::kDefaultTolerance, [&](auto i, auto j, auto k) { a.push_back({i, j, k}); });
  exact_fc_triples(WrenchTable(s), [&](auto i, auto j, auto k) { b.push_back({i, j, k}); });
  CHECK(a == b);
  const fast::ShadowReport r = fast::run_shadow(edge_through_contact(Q(0)), 0.0, false);
  const std::string text = fast::shadow_text(r);
  CHECK(text.rfind("shadow: decisions ", 0) == 0);
  CHECK(text.find("grasps: missing " + std::to_string(r.missing.size()) + " extra " + std::to_string(r.extra.size())) !=
        std::string::npos);
  const auto j = fast::shadow_json(r);
  CHECK(j["disagreements"].get<std::uint64_t>() == r.disagreements);
  CHECK(j["per_decision"].size() == static_cast<std::size_t>(Decision::kCount));
}

TEST_CASE("shadow per condition: an anchor edge 1e-13 off a contact is the A.1 row the double engine gets wrong") {
  // The default tolerance takes det[w_1l, w_1r, w_0l] ≈ 1e-13 for a zero: the double engine
  // evaluates A.1 on F_1 where the exact one has no incidence; the shadow names the condition,
  // its row, the anchor and the contact.
  const ContactSet p = edge_through_contact(Q(1, mpz_class("10000000000000")));
  const fast::ShadowReport r = fast::run_shadow(p, fast::kDefaultTolerance, false);
  REQUIRE_FALSE(r.kept_conditions.empty());
  const auto& first = r.kept_conditions.front();
  CHECK(first.condition == Condition::kA1);
  CHECK(first.anchor == 0);
  CHECK(first.contacts[0] == 1);
  CHECK(first.sign.fast_answer != first.sign.exact_answer);
  const auto& a1 = r.rows[static_cast<std::size_t>(Condition::kA1)];
  CHECK(a1[first.row].evaluations > 0);
  CHECK(a1[first.row].disagreements > 0);
  // Text and JSON: one line per condition and row, the first disagreement named.
  const std::string text = fast::shadow_text(r);
  for (const char* line : {"A.1 row 1 ", "A.1 row 6 ", "A.2 row 6 ", "A.3 row 8 ", "A.4 row 6 ", "(a) ", "(c) "})
    CHECK(text.find(line) != std::string::npos);
  CHECK(text.find("first condition disagreements") != std::string::npos);
  CHECK(text.find("A.1 row " + std::to_string(first.row) + ", anchor 0, contacts 1") != std::string::npos);
  const nlohmann::json j = fast::shadow_json(r);
  CHECK(j["per_condition"].size() == 6 + 6 + 8 + 6 + 4 + 3 + 2);  // … (a), (c), the rule 1–3, the split 1–2
  CHECK(j["first_condition_disagreements"][0]["condition"] == "A.1");
  CHECK(j["first_condition_disagreements"][0]["anchor"] == 0);
  // On the exact incidence the same rows are evaluated with no disagreement.
  const fast::ShadowReport e = fast::run_shadow(edge_through_contact(Q(0)), fast::kDefaultTolerance, false);
  CHECK(e.rows[static_cast<std::size_t>(Condition::kA1)][first.row].evaluations > 0);
  for (const auto& rows : e.rows)
    for (const auto& c : rows) CHECK(c.disagreements == 0);
}

TEST_CASE("fuzz notes name the first condition the double engine got wrong") {
  const ContactSet off = edge_through_contact(Q(1, mpz_class("10000000000000")));
  const std::string line = fuzz::fast_first_condition(off, fast::kDefaultTolerance);
  CHECK(line.rfind("fast first condition A.1 row ", 0) == 0);
  CHECK(line.find(", anchor 0, contacts 1") != std::string::npos);
  CHECK(line.find("fast 0 / exact") != std::string::npos);
  // No disagreement at all on the exact incidence.
  CHECK(fuzz::fast_first_condition(edge_through_contact(Q(0)), fast::kDefaultTolerance) ==
        "fast first condition none (no sign disagreed)");
}
