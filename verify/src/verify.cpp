#include "exactgrasp/verify/verify.hpp"

#include <algorithm>
#include <map>

#include "exactgrasp/exact/oracle.hpp"

namespace exactgrasp {
namespace {

std::uint64_t pack(const Grasp& g) {
  std::uint64_t k = 0;
  for (auto c : g) k = (k << 21) | c;
  return k;
}
Grasp unpack(std::uint64_t k, std::size_t arity) {
  Grasp g(arity);
  for (std::size_t a = arity; a-- > 0;) {
    g[a] = static_cast<std::uint32_t>(k & ((1u << 21) - 1));
    k >>= 21;
  }
  return g;
}

std::string vec_text(const Wrench& v) {
  return "(" + v.x.get_str() + ", " + v.y.get_str() + ", " + v.t.get_str() + ")";
}

}  // namespace

std::string wrench_name(const Grasp& grasp, std::size_t position) {
  return "w_" + std::to_string(grasp[position / 2]) + (position % 2 ? "r" : "l");
}

std::vector<std::string> explain_not_fc(const ContactSet& set, const Grasp& grasp) {
  const auto w = grasp_wrenches(set, grasp);
  const Certificate cert = certify_wrenches(w);
  std::vector<std::string> out;
  if (cert.fc) return {"force closure (no separating plane exists)"};
  std::string on, off;
  std::size_t n_on = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (sgn(dot(cert.normal, w[k])) == 0) {
      on += (on.empty() ? "" : ", ") + wrench_name(grasp, k);
      ++n_on;
    }
  }
  out.push_back("not force closure: every boundary wrench v.w >= 0 for the normal v = " +
                vec_text(cert.normal));
  out.push_back(on.empty() ? "no wrench lies on that plane (not FC with room to spare)"
                           : "on the plane v.w = 0: " + on);
  if (n_on == w.size())
    out.push_back("degenerate: all wrenches lie in one plane (the grasp wrenches span at most 2 dimensions)");
  else if (n_on >= 3)
    out.push_back("degenerate: three or more wrenches on the separating plane; the grasp sits exactly "
                  "on the force-closure boundary, where a tolerance or rounding turns it FC");
  return out;
}

std::vector<std::string> explain_fc(const ContactSet& set, const Grasp& grasp) {
  const auto w = grasp_wrenches(set, grasp);
  // For the plane of each independent pair (u, v): the largest sin² of the angle between a wrench
  // and the plane on each side; the weaker side is that plane's margin. sin²θ(w) =
  // det[u,v,w]² / (|u×v|² |w|²), an exact rational.
  bool have = false;
  Q best;
  std::size_t bu = 0, bv = 0, bw = 0;
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = a + 1; b < w.size(); ++b) {
      const Wrench n = cross(w[a], w[b]);
      if (is_zero(n)) continue;
      const Q nn = dot(n, n);
      Q pos = 0, neg = 0;
      std::size_t pk = 0, nk = 0;
      for (std::size_t c = 0; c < w.size(); ++c) {
        const Q d = dot(n, w[c]);
        const Q s2 = d * d / (nn * dot(w[c], w[c]));
        if (sgn(d) > 0 && s2 > pos) pos = s2, pk = c;
        if (sgn(d) < 0 && s2 > neg) neg = s2, nk = c;
      }
      const Q m = std::min(pos, neg);
      const std::size_t mk = pos < neg ? pk : nk;
      if (!have || m < best) best = m, bu = a, bv = b, bw = mk, have = true;
    }
  if (!have || sgn(best) <= 0) return {"not force closure"};
  return {"force closure; smallest positive margin sin^2(theta) = " + best.get_str() + " (~" +
              to_decimal(best) + ")",
          "attained at the plane of " + wrench_name(grasp, bu) + ", " + wrench_name(grasp, bv) +
              ": on its weaker side the farthest wrench is " + wrench_name(grasp, bw)};
}

VerifyReport verify_grasps(const ContactSet& set, const std::vector<ReportedGrasp>& reported,
                           std::size_t arity) {
  VerifyReport r;
  const WrenchTable table(set);
  std::vector<std::uint64_t> truth;
  if (arity == 2) {
    for (const auto& [j, k] : fc_pairs(table)) truth.push_back(pack({j, k}));
  } else {
    for_each_fc_triple(table, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
      truth.push_back(pack({i, j, k}));
    });
  }
  // truth is produced in lexicographic order, which is the packed order.
  std::map<std::uint64_t, std::vector<std::size_t>> lines;
  for (const auto& g : reported) {
    Grasp s = g.grasp;
    std::sort(s.begin(), s.end());
    lines[pack(s)].push_back(g.line);
  }
  std::vector<std::uint64_t> rep;
  rep.reserve(lines.size());
  for (const auto& [k, l] : lines) {
    rep.push_back(k);
    if (l.size() > 1) r.duplicates.push_back({unpack(k, arity), l});
  }
  std::size_t a = 0, b = 0;
  while (a < truth.size() || b < rep.size()) {
    if (b == rep.size() || (a < truth.size() && truth[a] < rep[b])) {
      const Grasp g = unpack(truth[a++], arity);
      r.differences.push_back({g, true, explain_fc(set, g)});
      ++r.missing;
    } else if (a == truth.size() || rep[b] < truth[a]) {
      const Grasp g = unpack(rep[b++], arity);
      r.differences.push_back({g, false, explain_not_fc(set, g)});
      ++r.extra;
    } else {
      ++a, ++b, ++r.agree;
    }
  }
  return r;
}

}  // namespace exactgrasp
