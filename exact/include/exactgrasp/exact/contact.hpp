// The contact model (theory.md §1): a point contact with a friction cone, its boundary wrenches and fan.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "exactgrasp/exact/error.hpp"
#include "exactgrasp/exact/geometry.hpp"

namespace exactgrasp {

// A frictional point contact. left/right are the counter-clockwise and clockwise
// friction-cone edges; the cone from right counter-clockwise to left spans [0, π).
struct Contact {
  Vec2 p;
  Vec2 left, right;
  std::string id;         // optional user label ("" if none)
  Where where;            // where in the input it was defined (for messages)
};

// Edges from an inward normal n ≠ 0 and μ ≥ 0: e_l = n + μ n⊥, e_r = n − μ n⊥, n⊥ = (−n_y, n_x).
Contact contact_from_normal(const Vec2& p, const Vec2& n, const Q& mu);

// Checks the contract of an explicit-edge contact (nonzero edges, cone angle in [0, π)).
// Returns an error message, or nothing if the edges are valid.
std::optional<std::string> edge_problem(const Vec2& left, const Vec2& right);

// The two boundary wrenches of a contact: w_l = w(e_l, p), w_r = w(e_r, p). F_c = SPAN+{w_l, w_r}.
struct Fan {
  Wrench l, r;
};
Fan fan_of(const Contact& c);

struct ContactSet {
  std::vector<Contact> contacts;
  std::string source;  // file name or label, for messages
  std::size_t size() const { return contacts.size(); }
};

// All boundary wrenches in the canonical order w_{0l}, w_{0r}, w_{1l}, … (index 2c is left, 2c+1 right).
std::vector<Wrench> boundary_wrenches(const ContactSet& set);

}  // namespace exactgrasp
