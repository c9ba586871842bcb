#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp {

Contact contact_from_normal(const Vec2& p, const Vec2& n, const Q& mu) {
  const Vec2 perp{-n.y, n.x};
  Contact c;
  c.p = p;
  c.left = {n.x + mu * perp.x, n.y + mu * perp.y};
  c.right = {n.x - mu * perp.x, n.y - mu * perp.y};
  return c;
}

std::optional<std::string> edge_problem(const Vec2& left, const Vec2& right) {
  if (is_zero(left)) return "left edge is the zero vector";
  if (is_zero(right)) return "right edge is the zero vector";
  const int s = sgn(cross(right, left));
  // right -> left counter-clockwise spans an angle in [0, π): either a proper left turn,
  // or the same direction (a frictionless contact).
  if (s > 0) return std::nullopt;
  if (s == 0 && sgn(dot(right, left)) > 0) return std::nullopt;
  if (s == 0) return "edges are opposite: the cone would span exactly π";
  return "the cone from the right edge counter-clockwise to the left edge spans more than π "
         "(are left and right swapped?)";
}

Fan fan_of(const Contact& c) { return {wrench_of(c.left, c.p), wrench_of(c.right, c.p)}; }

std::vector<Wrench> boundary_wrenches(const ContactSet& set) {
  std::vector<Wrench> w;
  w.reserve(2 * set.size());
  for (const auto& c : set.contacts) {
    const Fan f = fan_of(c);
    w.push_back(f.l);
    w.push_back(f.r);
  }
  return w;
}

}  // namespace exactgrasp
