// The independent certificate checker and the certificate JSON-lines format.
#include <doctest/doctest.h>

#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/certificate_io.hpp"
#include "exactgrasp/verify/checker.hpp"

using namespace exactgrasp;

namespace {
std::vector<Certificate> all_certificates(const ContactSet& s) {
  std::vector<Certificate> out;
  const auto n = static_cast<std::uint32_t>(s.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j + 1; k < n; ++k) out.push_back(certify(s, {i, j, k}));
  return out;
}
}  // namespace

TEST_CASE("certificates round-trip through JSON lines and pass the checker") {
  fuzz::Rng rng(5);
  std::size_t total_fc = 0, total = 0;
  for (const ContactSet& s : {fuzz::grid_rectangle(2, 1, 2, Q(1, 2)), fuzz::random_polygon(rng, 7, 5, Q(1, 3)),
                              fuzz::perturb(fuzz::grid_rectangle(1, 1, 2, Q(1)), rng, 45)}) {
    const auto certs = all_certificates(s);
    std::string text;
    std::size_t fc = 0;
    for (const auto& c : certs) {
      text += certificate_json_line(c) + "\n";
      fc += c.fc;
    }
    total_fc += fc;
    total += certs.size();
    const auto back = read_certificates(text, "certs.jsonl", s.size());
    REQUIRE(back.size() == certs.size());
    for (std::size_t k = 0; k < certs.size(); ++k) {
      CHECK(back[k].grasp == certs[k].grasp);
      CHECK(back[k].fc == certs[k].fc);
      CHECK(back[k].lambda == certs[k].lambda);
      CHECK(back[k].normal == certs[k].normal);
      CHECK(check_certificate(s, back[k]) == "");
    }
  }
  CHECK(total_fc > 0);
  CHECK(total_fc < total);
}

TEST_CASE("the checker rejects tampered certificates") {
  const ContactSet s = fuzz::grid_rectangle(2, 1, 2, Q(1, 2));
  const auto certs = all_certificates(s);
  const Certificate* fc = nullptr;
  const Certificate* nfc = nullptr;
  for (const auto& c : certs) {
    if (c.fc && !fc) fc = &c;
    if (!c.fc && !nfc) nfc = &c;
  }
  REQUIRE(fc);
  REQUIRE(nfc);
  SUBCASE("a lambda set to 0") {
    Certificate t = *fc;
    t.lambda[2] = 0;
    CHECK(check_certificate(s, t).find("lambda[2] is not > 0") != std::string::npos);
  }
  SUBCASE("a lambda with its sign flipped") {
    Certificate t = *fc;
    t.lambda[0] = -t.lambda[0];
    CHECK(check_certificate(s, t) != "");
  }
  SUBCASE("a lambda changed by a tiny rational: the sum is no longer zero") {
    Certificate t = *fc;
    t.lambda[1] += Q(1, mpz_class(1) << 80);
    CHECK(check_certificate(s, t).find("sum of lambda*w") != std::string::npos);
  }
  SUBCASE("a dependent basis") {
    Certificate t = *fc;
    t.basis = {0, 0, 1};
    CHECK(check_certificate(s, t) == "the basis wrenches are dependent");
  }
  SUBCASE("the FC certificate claimed for another grasp") {
    Certificate t = *fc;
    t.grasp = nfc->grasp;
    CHECK(check_certificate(s, t) != "");
  }
  SUBCASE("a normal with one component flipped cuts a wrench") {
    Certificate t = *nfc;
    bool some_fails = false;
    for (int k = 0; k < 3; ++k) {
      Certificate u = t;
      Q* comp[3] = {&u.normal.x, &u.normal.y, &u.normal.t};
      if (sgn(*comp[k]) == 0) continue;
      *comp[k] = -*comp[k];
      some_fails |= check_certificate(s, u) != "";
    }
    CHECK(some_fails);
    Certificate n = t;
    n.normal = -n.normal;
    CHECK(check_certificate(s, n).find("cuts that wrench") != std::string::npos);
  }
  SUBCASE("a zero normal") {
    Certificate t = *nfc;
    t.normal = {Q(0), Q(0), Q(0)};
    CHECK(check_certificate(s, t) == "the normal is the zero vector");
  }
  SUBCASE("not FC claimed for an FC grasp: no normal can work") {
    Certificate t = *fc;
    t.fc = false;
    for (const Wrench& v : {Wrench{Q(1), Q(0), Q(0)}, Wrench{Q(0), Q(0), Q(1)}, Wrench{Q(-1), Q(2), Q(5)}})
    {
      t.normal = v;
      CHECK(check_certificate(s, t) != "");
    }
  }
  SUBCASE("index out of range and repeated") {
    Certificate t = *fc;
    t.grasp = {0, 1, 99};
    CHECK(check_certificate(s, t).find("out of range") != std::string::npos);
    t.grasp = {0, 1, 1};
    CHECK(check_certificate(s, t).find("repeated") != std::string::npos);
  }
}

TEST_CASE("certificate reader: exact numbers and clear errors") {
  const std::string ok =
      R"({"grasp": [0, 1, 2], "fc": true, "basis": [0, 3, 5], "lambda": ["1", "5/2", 1, 0.25, "7/4", 2e1]})";
  const auto c = read_certificates(ok + "\n\n", "c.jsonl", 3);
  REQUIRE(c.size() == 1);
  CHECK(c[0].lambda[3] == Q(1, 4));
  CHECK(c[0].lambda[5] == Q(20));
  auto fails = [](const std::string& text, std::size_t line, const std::string& field, const std::string& what) {
    try {
      read_certificates(text, "c.jsonl", 3);
      FAIL("accepted: " << text);
    } catch (const InputError& e) {
      CHECK(e.where().file == "c.jsonl");
      CHECK(e.where().line == line);
      CHECK(e.where().field == field);
      CHECK_MESSAGE(std::string(e.what()).find(what) != std::string::npos, e.what());
    }
  };
  fails("\n" + ok + "\n{\"grasp\": [0, 1, 3], \"fc\": false, \"normal\": [1, 0, 0]}", 3, "grasp", "out of range");
  fails(R"({"grasp": [0, 1, 1], "fc": false, "normal": [1, 0, 0]})", 1, "grasp", "repeated");
  fails(R"({"grasp": [0, 1, 2], "fc": false, "normal": [1, "nan", 0]})", 1, "normal[1]", "nan");
  fails(R"({"grasp": [0, 1, 2], "fc": false, "normal": [1, 0]})", 1, "normal", "three");
  fails(R"({"grasp": [0, 1, 2], "fc": true, "basis": [0, 1, 6], "lambda": [1,1,1,1,1,1]})", 1, "basis", "out of range");
  fails(R"({"grasp": [0, 1, 2], "fc": true, "basis": [0, 1, 2], "lambda": [1,1,1]})", 1, "lambda", "6 rationals");
  fails(R"({"grasp": [0, 1, 2], "fc": "yes", "normal": [1, 0, 0]})", 1, "fc", "true or false");
  fails(R"({"grasp": [0, 1, 2], "fc": false, "normal": [1, 0, 0], "note": 1})", 1, "note", "unknown key");
  fails(R"({"grasp": [0, 1, 2], "fc": false, "fc": true})", 1, "", "duplicate key 'fc'");
  fails(R"({"grasp": [0, 1, 2], "fc": false, "normal": [1, 0, 0])", 1, "", "invalid JSON");
  fails(R"([1, 2])", 1, "", "JSON object");
  // A byte order mark: skipped at the start of the file, an error anywhere else.
  CHECK(read_certificates("\xEF\xBB\xBF" + ok + "\n" + ok + "\n", "c.jsonl", 3).size() == 2);
  fails(ok + "\n\n\xEF\xBB\xBF" + ok + "\n", 3, "", "byte order mark is allowed only at the start");
}
