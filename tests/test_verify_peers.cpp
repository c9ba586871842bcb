// verify against outside-style peers (tests/peers/peers.hpp): on degenerate contact sets the
// missing/extra sets verify reports are exactly the symmetric difference between the peer's output
// and the brute-force truth, each explained by an exact degeneracy or a tiny margin; on generic
// sets the peers are right and verify reports nothing.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <set>
#include <string>
#include <vector>

#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/verify.hpp"
#include "peers/peers.hpp"

using namespace exactgrasp;
using Triple = std::array<std::uint32_t, 3>;

namespace {

// The truth straight from the definition, one triple at a time (not through compute_truth).
std::set<Triple> truth_of(const ContactSet& set) {
  std::set<Triple> t;
  const auto n = static_cast<std::uint32_t>(set.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k)
        if (positively_spans(grasp_wrenches(set, {i, j, k}))) t.insert({i, j, k});
  return t;
}

struct Outcome {
  std::set<Triple> missing, extra;
  std::multiset<std::string> keys;
  VerifyCounts counts;
};

Outcome verify_list(const ContactSet& set, const std::vector<Triple>& list) {
  Verification v(set, 3);
  for (std::size_t k = 0; k < list.size(); ++k) v.add(list[k].data(), k + 1);
  v.finish();
  Outcome o;
  o.counts = v.counts();
  v.for_each_difference([&](const std::uint32_t* g, bool missing, std::uint64_t) {
    (missing ? o.missing : o.extra).insert({g[0], g[1], g[2]});
    o.keys.insert(explain_grasp(set, {g[0], g[1], g[2]}).key);
  });
  return o;
}

// A square [0, 0.6]^2 where the 45-degree cone edges (mu = 1) of each contact pass exactly
// through other contacts: (0.2, 0) sees (0.6, 0.4) and (0, 0.2); (0.4, 0.6) sees both too.
ContactSet cone_edge_set(const Q& mu) {
  ContactSet s;
  s.source = "<cone edges>";
  const auto add = [&](const char* x, const char* y, int nx, int ny) {
    s.contacts.push_back(contact_from_normal({Q(x), Q(y)}, {Q(nx), Q(ny)}, mu));
  };
  add("1/5", "0", 0, 1);
  add("3/5", "2/5", -1, 0);
  add("2/5", "3/5", 0, -1);
  add("0", "1/5", 1, 0);
  add("2/5", "0", 0, 1);
  add("3/5", "1/5", -1, 0);
  add("1/5", "3/5", 0, -1);
  add("0", "2/5", 1, 0);
  return s;
}

// Exact degeneracies: the FC boundary, exact zero triple products, coplanar wrench points (for the
// hull peer). Rounding near the boundary adds the near-boundary keys. Never "not-fc" / "fc"
// (a clear margin with nothing degenerate): that would mean the peers have plain bugs.
const std::set<std::string> kExactDegenerate = {"on-boundary", "rank-deficient", "fc-zero", "hull-degenerate",
                                                "fc-hull-degenerate"};
const std::set<std::string> kRounding = {"on-boundary",      "rank-deficient",  "fc-zero",
                                         "hull-degenerate",  "fc-hull-degenerate", "near-boundary",
                                         "fc-near-boundary"};

}  // namespace

TEST_CASE("peers on generic sets: right, and verify reports nothing") {
  fuzz::Rng rng(20240601);
  std::size_t total_fc = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const ContactSet set = fuzz::random_polygon(rng, 11, 7, trial % 2 ? Q(1, 2) : Q(1, 5));
    const std::set<Triple> truth = truth_of(set);
    total_fc += truth.size();
    for (auto kind : {peers::Kind::hull, peers::Kind::lp, peers::Kind::det}) {
      INFO("trial " << trial << " peer " << std::string(peers::name(kind)));
      const auto list = peers::fc_triples(set, kind, 1e-9);
      CHECK(std::set<Triple>(list.begin(), list.end()) == truth);
      const Outcome o = verify_list(set, list);
      CHECK(o.counts.missing == 0);
      CHECK(o.counts.extra == 0);
      CHECK(o.counts.agree == truth.size());
    }
  }
  CHECK(total_fc > 100);  // the sets have FC triples to get right
}

TEST_CASE("peers on degenerate sets: verify reports exactly their errors, each with its reason") {
  struct Case {
    std::string name;
    ContactSet set;
    double eps;
    const std::set<std::string>* keys;  // the reasons the errors may have
  };
  fuzz::Rng rng(7);
  std::vector<Case> cases;
  // Grid-sampled rectangles with decimal coordinates (0.1 steps, 0.2 steps), mu = 1/2 and 1; a
  // cone edge through other contacts. Plain double signs (eps = 0) err on exact zeros.
  cases.push_back({"grid 1x1/10 mu=1/2", fuzz::grid_rectangle(1, 1, 10, Q(1, 2)), 0.0, &kExactDegenerate});
  cases.push_back({"grid 2x1/5 mu=1", fuzz::grid_rectangle(2, 1, 5, Q(1)), 0.0, &kExactDegenerate});
  cases.push_back({"cone edges mu=1", cone_edge_set(Q(1)), 0.0, &kExactDegenerate});
  cases.push_back({"cone edges mu=1/2", cone_edge_set(Q(1, 2)), 0.0, &kExactDegenerate});
  // 1e-13 perturbations (2^-43): a tolerance of 1e-9 cannot see them.
  cases.push_back({"grid 1x1/5 mu=1/2 perturbed", fuzz::perturb(fuzz::grid_rectangle(1, 1, 5, Q(1, 2)), rng, 43), 1e-9, &kRounding});
  cases.push_back({"grid 2x1/5 mu=1 perturbed", fuzz::perturb(fuzz::grid_rectangle(2, 1, 5, Q(1)), rng, 43), 1e-9, &kRounding});
  cases.push_back({"cone edges mu=1 perturbed", fuzz::perturb(cone_edge_set(Q(1)), rng, 43), 1e-9, &kRounding});
  std::size_t total_errors = 0;
  std::set<std::string> peers_that_erred;
  for (const Case& c : cases) {
    const std::set<Triple> truth = truth_of(c.set);
    for (auto kind : {peers::Kind::hull, peers::Kind::lp, peers::Kind::det}) {
      INFO(c.name << ", peer " << std::string(peers::name(kind)) << ", eps " << c.eps);
      const auto list = peers::fc_triples(c.set, kind, c.eps);
      const std::set<Triple> reported(list.begin(), list.end());
      std::set<Triple> want_missing, want_extra;
      std::set_difference(truth.begin(), truth.end(), reported.begin(), reported.end(),
                          std::inserter(want_missing, want_missing.end()));
      std::set_difference(reported.begin(), reported.end(), truth.begin(), truth.end(),
                          std::inserter(want_extra, want_extra.end()));
      const Outcome o = verify_list(c.set, list);
      CHECK(o.missing == want_missing);
      CHECK(o.extra == want_extra);
      CHECK(o.counts.missing == want_missing.size());
      CHECK(o.counts.extra == want_extra.size());
      CHECK(o.counts.agree == reported.size() - want_extra.size());
      for (const auto& key : o.keys) CHECK_MESSAGE(c.keys->count(key) == 1, "unexpected reason " << key);
      total_errors += want_missing.size() + want_extra.size();
      if (!want_missing.empty() || !want_extra.empty()) peers_that_erred.insert(peers::name(kind));
    }
  }
  // The sets are degenerate enough that the peers do err (otherwise the test would prove nothing).
  CHECK(total_errors > 0);
  CHECK(peers_that_erred.size() == 3);
  MESSAGE("peer errors found and explained: " << total_errors);
}

TEST_CASE("a peer with a plain bug: its errors are reported exactly and explained as not a tolerance issue") {
  // The naive hull peer tests the points defining each plane too: at eps = 0 their rounded offsets
  // hide facets, on generic input as well. verify must still list exactly its errors, and call
  // (some of) them clear-margin errors rather than degeneracies.
  const ContactSet set = fuzz::grid_rectangle(1, 1, 10, Q(1, 2));
  const std::set<Triple> truth = truth_of(set);
  const auto list = peers::fc_triples(set, peers::Kind::naive_hull, 0.0);
  const std::set<Triple> reported(list.begin(), list.end());
  std::set<Triple> want_extra, want_missing;
  std::set_difference(reported.begin(), reported.end(), truth.begin(), truth.end(),
                      std::inserter(want_extra, want_extra.end()));
  std::set_difference(truth.begin(), truth.end(), reported.begin(), reported.end(),
                      std::inserter(want_missing, want_missing.end()));
  const Outcome o = verify_list(set, list);
  CHECK(o.extra == want_extra);
  CHECK(o.missing == want_missing);
  REQUIRE(!want_extra.empty());
  CHECK(o.keys.count("not-fc") > 0);
}
