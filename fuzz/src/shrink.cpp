#include "exactgrasp/fuzz/shrink.hpp"

#include <algorithm>

namespace exactgrasp::fuzz {

std::vector<Q> simpler_numbers(const Q& q) {
  std::vector<Q> c;
  auto push = [&](const Q& x) {
    if (x != q && std::find(c.begin(), c.end(), x) == c.end()) c.push_back(x);
  };
  push(Q(0));
  push(Q(sgn(q) < 0 ? -1 : 1));
  mpz_class t;  // toward zero
  mpz_tdiv_q(t.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  push(Q(t));
  mpz_class f, cl;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  mpz_cdiv_q(cl.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  push(Q(f));
  push(Q(cl));
  // Continued-fraction convergents h_k/k_k, shortest first (the last one is q itself).
  mpz_class a, num = q.get_num(), den = q.get_den();
  mpz_class h0 = 1, h1 = 0, k0 = 0, k1 = 1;  // h_{-1}, h_{-2}, k_{-1}, k_{-2}
  for (int steps = 0; steps < 64 && den != 0; ++steps) {
    mpz_fdiv_q(a.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
    const mpz_class h = a * h0 + h1, k = a * k0 + k1;
    h1 = h0, h0 = h, k1 = k0, k0 = k;
    push(Q(h, k));
    const mpz_class r = num - a * den;
    num = den, den = r;
  }
  return c;
}

namespace {

bool valid(const ContactSet& s) {
  for (const auto& c : s.contacts)
    if (edge_problem(c.left, c.right)) return false;
  return true;
}

// The same direction as a primitive integer vector.
Vec2 primitive(const Vec2& v) {
  mpz_class l;
  mpz_lcm(l.get_mpz_t(), v.x.get_den_mpz_t(), v.y.get_den_mpz_t());
  mpz_class x = v.x.get_num() * (l / v.x.get_den()), y = v.y.get_num() * (l / v.y.get_den());
  mpz_class g;
  mpz_gcd(g.get_mpz_t(), x.get_mpz_t(), y.get_mpz_t());
  if (g != 0) x /= g, y /= g;
  return {Q(x), Q(y)};
}

}  // namespace

ContactSet shrink(const ContactSet& set, const std::function<bool(const ContactSet&)>& fails, std::size_t budget,
                  ShrinkStats* stats) {
  ShrinkStats local;
  ShrinkStats& st = stats ? *stats : local;
  ContactSet cur = set;
  auto attempt = [&](const ContactSet& cand) {
    if (st.runs >= budget) {
      st.budget_exhausted = true;
      return false;
    }
    if (!valid(cand)) return false;
    ++st.runs;
    if (!fails(cand)) return false;
    ++st.accepted;
    cur = cand;
    return true;
  };
  bool progress = true;
  while (progress && !st.budget_exhausted) {
    progress = false;
    // 1. Drop contacts: chunks of n/2, n/4, …, 1.
    for (std::size_t chunk = std::max<std::size_t>(1, cur.size() / 2);; chunk /= 2) {
      for (std::size_t start = 0; start < cur.size() && cur.size() > 1;) {
        ContactSet cand = cur;
        const std::size_t end = std::min(cur.size(), start + chunk);
        if (end - start >= cur.size()) break;  // keep at least one contact
        cand.contacts.erase(cand.contacts.begin() + static_cast<std::ptrdiff_t>(start),
                            cand.contacts.begin() + static_cast<std::ptrdiff_t>(end));
        if (attempt(cand)) progress = true;
        else start += chunk;
      }
      if (chunk <= 1) break;
    }
    // 2. Edges as primitive integer vectors (the same cone; a float engine may still care).
    for (std::size_t k = 0; k < cur.size(); ++k) {
      ContactSet cand = cur;
      cand.contacts[k].left = primitive(cur.contacts[k].left);
      cand.contacts[k].right = primitive(cur.contacts[k].right);
      if (!(cand.contacts[k].left == cur.contacts[k].left && cand.contacts[k].right == cur.contacts[k].right) &&
          attempt(cand))
        progress = true;
    }
    // 3. Every number toward small integers and short fractions.
    for (std::size_t k = 0; k < cur.size(); ++k)
      for (int f = 0; f < 6; ++f) {
        auto field = [f](Contact& c) -> Q& {
          switch (f) {
            case 0: return c.p.x;
            case 1: return c.p.y;
            case 2: return c.left.x;
            case 3: return c.left.y;
            case 4: return c.right.x;
            default: return c.right.y;
          }
        };
        const Q orig = field(cur.contacts[k]);
        for (const Q& x : simpler_numbers(orig)) {
          // Only simpler: a smaller denominator, or the same one with a smaller numerator.
          if (!(x.get_den() < orig.get_den() || (x.get_den() == orig.get_den() && abs(x.get_num()) < abs(orig.get_num()))))
            continue;
          ContactSet cand = cur;
          field(cand.contacts[k]) = x;
          if (attempt(cand)) {
            progress = true;
            break;
          }
        }
      }
  }
  return cur;
}

}  // namespace exactgrasp::fuzz
