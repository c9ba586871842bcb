// verify --quality-column in the JSON report and the HTML page (docs/formats.md "verify
// --quality-column"): the "quality" object says, line for line, what the text report's quality
// section says, on several fuzz families and parameter sets; every row's exact value equals the
// library's; the rest of the JSON report is unchanged; the HTML page embeds the same object.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "exactgrasp/exact/quality.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/generators.hpp"

using namespace cli_test;
using exactgrasp::Q;

namespace {

Result expect(const TempDir& dir, const std::vector<std::string>& args, int status) {
  Result r = run_in(dir, args, default_timeout() * 4);
  CLI_REQUIRE_CLEAN(r);
  REQUIRE_MESSAGE(r.status == status, r);
  return r;
}

// The text report's quality section rebuilt from the JSON report's "quality" object.
std::string section_from_json(const nlohmann::json& q) {
  std::string s = "quality " + q["metric"].get<std::string>() + " listed " + std::to_string(q["listed"].get<int>()) +
                  " off " + std::to_string(q["off"].get<int>()) + " inversions " +
                  std::to_string(q["inversions"].get<int>()) + " of " + std::to_string(q["pairs"].get<int>()) +
                  " pairs (exact ties " + std::to_string(q["exact_ties"].get<int>()) + ", reported ties " +
                  std::to_string(q["reported_ties"].get<int>()) + ")\n";
  for (const auto& r : q["grasps"]) {
    if (!r["off"].get<bool>()) continue;
    std::string g;
    for (const auto& c : r["grasp"]) g += (g.empty() ? "" : " ") + std::to_string(c.get<int>());
    s += "quality-off " + g + "  reported " + r["reported"].get<std::string>() + "  exact " +
         r["exact"].get<std::string>() + "  line " + std::to_string(r["line"].get<int>()) + "\n";
  }
  s += "quality-tolerance |reported - eps| <= " + q["tolerance"].get<std::string>() + " (--tolerate-quality), parameters " +
       q["parameters"].get<std::string>() + "\n";
  return s;
}

}  // namespace

TEST_CASE("verify --json --quality-column: the quality object agrees with the text report on several families") {
  TempDir dir;
  struct Params {
    std::vector<std::string> args;
    exactgrasp::QualityParams params;
    Q tolerance;
  };
  exactgrasp::QualityParams linf, none, radius;
  linf.metric = exactgrasp::QualityMetric::Linf;
  none.normalisation = exactgrasp::ForceNormalisation::None;
  none.center = {Q(1, 3), Q(-1)};
  radius.max_radius = true;  // square roots: enclosures, every value off at EPS = 0
  for (auto* p : {&linf, &none, &radius}) p->digits = 8;
  exactgrasp::QualityParams plain;
  plain.digits = 8;
  const std::vector<Params> params = {
      {{"--digits", "8"}, plain, Q(0)},
      {{"--metric", "Linf", "--digits", "8", "--tolerate-quality", "1/2000"}, linf, Q(1, 2000)},
      {{"--normalise", "none", "--center", "1/3", "-1", "--digits", "8"}, none, Q(0)},
      {{"--torque-scale", "max-radius", "--digits", "8", "--tolerate-quality", "1/1000"}, radius, Q(1, 1000)}};
  // Six families, each with its parameter set (Linf on a small generic case: 3^3 hull points a
  // triple); under the sanitizers every other one.
  const std::vector<std::pair<std::string, std::size_t>> chosen = {
      {"generic", 1}, {"line-of-action", 3}, {"a1", 0}, {"parallel", 2}, {"polygon", 3}, {"near-generic", 0}};
  std::size_t families = 0, rows = 0, off = 0, inversions = 0;
  for (std::size_t f = 0; f < chosen.size(); f += sanitized() ? 2 : 1) {
    const exactgrasp::fuzz::Family* found = exactgrasp::fuzz::find_family(chosen[f].first);
    REQUIRE(found);
    const auto& fam = *found;
    CAPTURE(fam.name);
    exactgrasp::fuzz::Rng rng(11);
    exactgrasp::fuzz::GenOptions o;
    o.max_n = 5;
    const auto g = exactgrasp::fuzz::generate(fam, rng, o);
    const exactgrasp::ContactSet& set = g.set;
    const std::size_t n = set.contacts.size();
    if (n < 3) continue;
    dir.write("c.json", exactgrasp::fuzz::canonical_json(set));
    const Params& p = params[chosen[f].second];
    const std::string shown_args = p.args.empty() ? std::string() : p.args[0] + " " + p.args[1];
    CAPTURE(shown_args);
    // every triple, reported as: the enclosure's lower end, that plus 1/100, or 1/4 (reported ties)
    std::string csv = "i,j,k,quality\n";
    std::vector<exactgrasp::Quality> exact;
    std::size_t t = 0;
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        for (std::uint32_t k = j + 1; k < n; ++k, ++t) {
          exact.push_back(exactgrasp::grasp_quality(set, {i, j, k}, p.params));
          const Q lower = exact.back().lower;
          const Q r = t % 3 == 0 ? lower : t % 3 == 1 ? Q(lower + Q(1, 100)) : Q(1, 4);
          csv += std::to_string(i) + "," + std::to_string(j) + "," + std::to_string(k) + "," + r.get_str() + "\n";
        }
    dir.write("q.csv", csv);
    std::vector<std::string> args = {"verify", "--columns", "i,j,k", "--quality-column", "quality"};
    args.insert(args.end(), p.args.begin(), p.args.end());
    args.insert(args.end(), {"c.json", "q.csv"});
    const Result text = run_in(dir, args, default_timeout() * 6);
    CLI_REQUIRE_CLEAN(text);
    REQUIRE_MESSAGE((text.status == 0 || text.status == 1), text);
    std::vector<std::string> jargs = args;
    jargs.insert(jargs.begin() + 1, "--json");
    const Result json = expect(dir, jargs, text.status);
    const nlohmann::json j = nlohmann::json::parse(json.out);
    REQUIRE(j.contains("quality"));
    const nlohmann::json& q = j["quality"];
    // line for line: the section after the text report
    const std::size_t at = text.out.find("\nquality ");
    REQUIRE(at != std::string::npos);
    CHECK(text.out.substr(at + 1) == section_from_json(q));
    // the parameters
    CHECK(q["column"] == "quality");
    CHECK(q["metric"] == exactgrasp::metric_name(p.params.metric));
    CHECK(q["normalise"] == exactgrasp::normalisation_name(p.params.normalisation));
    CHECK(q["center"] == nlohmann::json({p.params.center.x.get_str(), p.params.center.y.get_str()}));
    CHECK(q["torque_scale"] == (p.params.max_radius ? std::string("max-radius") : std::string("1")));
    CHECK(q["digits"] == 8);
    CHECK(q["tolerance"] == p.tolerance.get_str());
    const auto pairs = q["pairs"].get<std::uint64_t>();
    CHECK(pairs == t * (t - 1) / 2);
    CHECK(Q(q["kendall_distance"].get<std::string>()) == (pairs ? Q(Q(q["inversions"].get<std::uint64_t>()) / Q(pairs)) : Q(0)));
    // every row against the library: the exact value, the off decision, the exact ranks
    REQUIRE(q["grasps"].size() == t);
    std::size_t n_off = 0;
    for (std::size_t r = 0; r < t; ++r) {
      const auto& row = q["grasps"][r];
      const exactgrasp::Quality& e = exact[r];
      CHECK(row["line"] == r + 2);
      CHECK(row["fc"] == e.fc);
      CHECK(row["eps2"] == (e.rational ? nlohmann::json(e.eps2.get_str()) : nlohmann::json(nullptr)));
      CHECK(row["eps"] == (e.eps ? nlohmann::json(e.eps->get_str()) : nlohmann::json(nullptr)));
      CHECK(row["lower"] == exactgrasp::fixed_decimal(e.lower, 8));
      CHECK(row["upper"] == exactgrasp::fixed_decimal(e.upper, 8));
      const Q reported(row["reported"].get<std::string>());
      const bool is_off = e.exact.compare(Q(reported - p.tolerance)) < 0 || e.exact.compare(Q(reported + p.tolerance)) > 0;
      CHECK(row["off"] == is_off);
      n_off += is_off;
      for (std::size_t s = 0; s < r; ++s) {
        const int c = e.exact.compare(exact[s].exact);
        const auto a = row["rank"].get<std::size_t>(), b = q["grasps"][s]["rank"].get<std::size_t>();
        CHECK((c < 0 ? a < b : c > 0 ? a > b : a == b));
      }
    }
    CHECK(q["off"] == n_off);
    CHECK((text.status == 1) == (n_off > 0 || j["missing"] != 0 || j["extra"] != 0));
    // the rest of the JSON report is verify --json's without the option
    nlohmann::json rest = j;
    rest.erase("quality");
    const Result plain_json = run_in(dir, {"verify", "--json", "--columns", "i,j,k", "c.json", "q.csv"}, default_timeout() * 4);
    CLI_REQUIRE_CLEAN(plain_json);
    CHECK(rest == nlohmann::json::parse(plain_json.out));
    // the HTML page embeds the same report (on the first families)
    if (families < 2) {
      std::vector<std::string> hargs = args;
      hargs.insert(hargs.begin() + 1, {"--html", "r.html"});
      CHECK(expect(dir, hargs, text.status).out == text.out);
      const std::string page = dir.read("r.html");
      const std::string open = "id=\"eg-report\"";
      const std::size_t from = page.find('>', page.find(open)) + 1;
      const std::string embedded = page.substr(from, page.find("</script>", from) - from);
      CHECK(nlohmann::json::parse(embedded) == j);
    }
    ++families;
    rows += t;
    off += n_off;
    inversions += q["inversions"].get<std::size_t>();
  }
  MESSAGE(families << " families, " << rows << " listed grasps, " << off << " off, " << inversions << " inversions");
  CHECK(families >= (sanitized() ? 2u : 5u));
  CHECK(off > 0);
  CHECK(off < rows);
  CHECK(inversions > 0);
}

TEST_CASE("verify --json --quality-column: the box5 example, exactly") {
  TempDir dir;
  dir.copy("cli/box5.txt", "box5.txt");
  dir.write("theirs.csv", "i,j,k,quality\n0,1,2,0.5\n0,3,4,0.4082\n1,3,4,0.41\n2,3,4,0.45\n");
  const Result r = expect(dir, {"verify", "--json", "--columns", "i,j,k", "--quality-column", "quality", "--center", "2", "1",
                                "--digits", "6", "--tolerate-quality", "0.001", "box5.txt", "theirs.csv"},
                          1);
  const nlohmann::ordered_json q = nlohmann::ordered_json::parse(r.out)["quality"];
  CHECK(q.dump() ==
        "{\"column\":\"quality\",\"metric\":\"L1\",\"center\":[\"2\",\"1\"],\"torque_scale\":\"1\",\"normalise\":\"normal\","
        "\"digits\":6,\"tolerance\":\"1/1000\",\"parameters\":\"center (2, 1), torque scale 1, normalise normal\","
        "\"listed\":4,\"off\":2,\"pairs\":6,\"inversions\":0,\"kendall_distance\":\"0\",\"exact_ties\":3,\"reported_ties\":0,"
        "\"grasps\":["
        "{\"grasp\":[0,1,2],\"line\":2,\"reported\":\"1/2\",\"exact\":\"1/2\",\"fc\":true,\"eps2\":\"1/4\",\"eps\":\"1/2\","
        "\"lower\":\"0.500000\",\"upper\":\"0.500000\",\"eps_decimal\":\"0.5\",\"rank\":1,\"off\":false},"
        "{\"grasp\":[0,3,4],\"line\":3,\"reported\":\"2041/5000\",\"exact\":\"in [0.408248, 0.408249]\",\"fc\":true,"
        "\"eps2\":\"1/6\",\"eps\":null,\"lower\":\"0.408248\",\"upper\":\"0.408249\",\"eps_decimal\":\"0.40825\",\"rank\":0,"
        "\"off\":false},"
        "{\"grasp\":[1,3,4],\"line\":4,\"reported\":\"41/100\",\"exact\":\"in [0.408248, 0.408249]\",\"fc\":true,"
        "\"eps2\":\"1/6\",\"eps\":null,\"lower\":\"0.408248\",\"upper\":\"0.408249\",\"eps_decimal\":\"0.40825\",\"rank\":0,"
        "\"off\":true},"
        "{\"grasp\":[2,3,4],\"line\":5,\"reported\":\"9/20\",\"exact\":\"in [0.408248, 0.408249]\",\"fc\":true,"
        "\"eps2\":\"1/6\",\"eps\":null,\"lower\":\"0.408248\",\"upper\":\"0.408249\",\"eps_decimal\":\"0.40825\",\"rank\":0,"
        "\"off\":true}]}");
  // --one-based: the grasps count from 1, as every other grasp array of the report and the text
  dir.write("one.csv", "i,j,k,quality\n1,2,3,0.5\n1,4,5,0.4082\n2,4,5,0.41\n3,4,5,0.45\n");
  const std::vector<std::string> one = {"verify", "--one-based", "--columns", "i,j,k", "--quality-column", "quality",
                                        "--center", "2", "1", "--digits", "6", "--tolerate-quality", "0.001", "box5.txt", "one.csv"};
  std::vector<std::string> one_json = one;
  one_json.insert(one_json.begin() + 1, "--json");
  const nlohmann::json oq = nlohmann::json::parse(expect(dir, one_json, 1).out)["quality"];
  CHECK(oq["grasps"][0]["grasp"] == nlohmann::json({1, 2, 3}));
  CHECK(oq["grasps"][3]["grasp"] == nlohmann::json({3, 4, 5}));
  CHECK(contains(expect(dir, one, 1).out, "\n" + section_from_json(oq)));
  CHECK(contains(section_from_json(oq), "quality-off 2 4 5  reported 41/100  exact in [0.408248, 0.408249]  line 4\n"));
}
