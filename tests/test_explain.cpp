// explain_triple: the triangle-corner configuration is force closure by A.4 (b2-iii), and the
// explanation shows what sits exactly on a boundary once a corner moves by 2^-60.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "conditions_fixtures.hpp"
#include "exactgrasp/exact/explain.hpp"

using namespace exactgrasp;
using namespace exactgrasp::testing;

namespace {

// Right isosceles triangle (0,0), (1,0), (0,1); each friction cone is exactly the interior angle,
// its edges along the two sides. The six boundary wrenches are three antipodal pairs (the side
// lines, traversed both ways).
ContactSet triangle(const Q& shift = Q(0)) {
  return set_of({ce({q(0), q(0)}, {q(0), q(1)}, {q(1), q(0)}),
                 ce({q(1) + shift, q(0)}, {q(-1), q(0)}, {q(-1), q(1)}),
                 ce({q(0), q(1)}, {q(1), q(-1)}, {q(0), q(-1)})});
}

}  // namespace

TEST_CASE("explain: triangle corners are FC by A.4 (b2-iii)") {
  const ContactSet s = triangle();
  const auto w = boundary_wrenches(s);
  // Three antipodal pairs: w_0r = −w_1l, w_1r = −w_2l, w_2r = −w_0l (up to positive scale).
  CHECK(is_zero(cross(w[1], w[2])));
  CHECK(sgn(dot(w[1], w[2])) < 0);
  const Explanation e = explain_triple(s, 0, 1, 2);
  CHECK(e.fc);
  CHECK(e.certificate.fc);
  CHECK(e.found);
  REQUIRE_FALSE(e.holding.empty());
  bool b2iii = false;
  for (const auto& c : e.holding) {
    CHECK(c.kind == CaseKind::CaseB2iii);  // nothing else holds: every other case is degenerate
    b2iii |= c.kind == CaseKind::CaseB2iii && c.seed_holds;
  }
  CHECK(b2iii);
  const std::string t = to_text(e);
  MESSAGE(t);
  CHECK(t.find("A.4") != std::string::npos);
  CHECK(t.find("b2-iii") != std::string::npos);
  CHECK(t.find("antipodal") != std::string::npos);
  CHECK(t.find("force closure (brute-force oracle)") != std::string::npos);
  const nlohmann::json j = to_json(e);
  CHECK(j["fc"] == true);
  CHECK(j["holding"][0]["case"] == "b2-iii");
  CHECK(j["certificate"]["lambda"].size() == 6);
  // The verifier's view: A.4 rests on exact equalities, and other cases sit on their boundary.
  const auto notes = boundary_notes(s, 2, 0, 1);
  CHECK_FALSE(notes.empty());
  bool coincide = false;
  for (const auto& n : notes) coincide |= n.find("× ") != std::string::npos;
  CHECK(coincide);
}

TEST_CASE("explain: a corner moved by 2^-60 breaks A.4; the explanation says what is degenerate") {
  for (int s : {-1, 1}) {
    const ContactSet st = triangle(Q(s) * tiny(60));
    const Explanation e = explain_triple(st, 0, 1, 2);
    INFO(to_text(e));
    for (const auto& c : e.holding) CHECK(c.kind != CaseKind::CaseB2iii);
    CHECK(e.fc == e.found);  // the union of the cases is right here, whichever way it goes
    CHECK(e.fc == oracle_fc(st, {0, 1, 2}));
  }
  // A non-FC triple: three contacts pushing the same way.
  const ContactSet same = set_of({cn(q(0), q(0), q(0), q(1), q(1, 2)), cn(q(1), q(0), q(0), q(1), q(1, 2)),
                                  cn(q(2), q(0), q(0), q(1), q(1, 2))});
  const Explanation e = explain_triple(same, 0, 1, 2);
  CHECK_FALSE(e.fc);
  CHECK_FALSE(e.found);
  CHECK(e.reasons.empty());
  CHECK(to_text(e).find("no case condition holds") != std::string::npos);
  const nlohmann::json j = to_json(e);
  CHECK(j["certificate"]["normal"].size() == 3);
  CHECK_THROWS(explain_triple(same, 0, 0, 1));
  CHECK_THROWS(explain_triple(same, 0, 1, 3));
}

TEST_CASE("explain: an FC pair inside the triple is named by (a)") {
  // Two opposed frictional contacts on a line: an FC pair {0, 1}.
  const ContactSet s = set_of({cn(q(0), q(0), q(1), q(0), q(1)), cn(q(2), q(0), q(-1), q(0), q(1)),
                               cn(q(1), q(5), q(0), q(-1), q(0))});
  const Explanation e = explain_triple(s, 0, 1, 2);
  CHECK(e.fc);
  bool pair = false;
  for (const auto& c : e.holding) pair |= c.kind == CaseKind::FanCrossing && c.grasp == Grasp{0, 1};
  CHECK(pair);
  CHECK(to_text(e).find("{0,1} is force closure") != std::string::npos);
}
