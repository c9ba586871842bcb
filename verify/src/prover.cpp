#include "exactgrasp/verify/prover.hpp"

#include <algorithm>
#include <stdexcept>

#include "exactgrasp/exact/oracle.hpp"

namespace exactgrasp {

namespace {

// Rank of a grasp among all grasps of its arity (colexicographic: C(k,3) + C(j,2) + i).
std::uint64_t rank_of(const std::uint32_t* g, std::size_t arity) {
  std::uint64_t r = 0;
  for (std::size_t t = 0; t < arity; ++t) {
    std::uint64_t c = 1;  // C(g[t], t + 1)
    for (std::size_t s = 0; s <= t; ++s) c = c * (g[t] - s) / (s + 1);
    r += g[t] > t ? c : 0;
  }
  return r;
}

std::uint64_t choose(std::uint64_t n, std::size_t k) {
  std::uint64_t c = 1;
  for (std::size_t s = 0; s < k; ++s) c = n < k ? 0 : c * (n - s) / (s + 1);
  return c;
}

// Calls f(grasp) for every ascending `arity`-subset of `from` (arity 2 or 3).
template <class F>
void for_each_subset(const std::vector<std::uint32_t>& from, std::size_t arity, F&& f) {
  const std::size_t m = from.size();
  std::uint32_t g[3];
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      g[0] = from[a];
      g[1] = from[b];
      if (arity == 2) {
        f(g);
        continue;
      }
      for (std::size_t c = b + 1; c < m; ++c) {
        g[2] = from[c];
        f(g);
      }
    }
}

void append_list(std::string& s, const std::vector<std::uint32_t>& v, char sep) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k) s += sep;
    s += std::to_string(v[k]);
  }
}

}  // namespace

Prover::Prover(const ContactSet& set) : table_(set), core_(table_) {}

void Prover::prove(std::span<const std::uint32_t> grasp, ProofLine& out) {
  const std::uint64_t before = core_.slow;
  core_.prove(grasp, out);
  stats.slow += core_.slow - before;
}

void Prover::support(std::uint32_t a, std::uint32_t b, int sign, std::vector<std::uint32_t>& out) const {
  out.clear();
  const auto ab = table_.pair(a, b);
  for (std::uint32_t c = 0; c < contacts(); ++c)
    if (sign * table_.orient(ab, a, b, 2 * c) >= 0 && sign * table_.orient(ab, a, b, 2 * c + 1) >= 0)
      out.push_back(c);
}

void Prover::prove_all(std::size_t arity, const std::function<void(const ProofLine&)>& out) {
  const auto n = static_cast<std::uint32_t>(contacts());
  ProofLine line;
  std::uint32_t g[3];
  for (g[0] = 0; g[0] < n; ++g[0])
    for (g[1] = g[0] + 1; g[1] < n; ++g[1]) {
      if (arity == 2) {
        prove({g, 2}, line);
        ++stats.grasps, ++(line.kind == ProofLine::fc ? stats.fc : stats.not_fc);
        out(line);
        continue;
      }
      for (g[2] = g[1] + 1; g[2] < n; ++g[2]) {
        prove({g, 3}, line);
        ++stats.grasps, ++(line.kind == ProofLine::fc ? stats.fc : stats.not_fc);
        out(line);
      }
    }
}

CoverCounts::CoverCounts(std::uint32_t n, std::size_t arity) : arity_(arity), count_(choose(n, arity), 0) {}

bool CoverCounts::proved(const std::uint32_t* g) const { return count_[rank_of(g, arity_)] > 0; }

void CoverCounts::mark(const ProofLine& l, int delta) {
  auto bump = [&](const std::uint32_t* g) {
    auto& c = count_[rank_of(g, arity_)];
    if (c != kSat) c = static_cast<std::uint16_t>(c + delta);
  };
  if (l.kind == ProofLine::not_fc) bump(l.contacts.data());
  else for_each_subset(l.contacts, arity_, bump);
}

std::vector<char> CoverCounts::prune(const std::vector<ProofLine>& lines) {
  std::vector<char> keep(lines.size(), 1);
  for (std::size_t k = lines.size(); k-- > 0;) {
    bool needed = false;
    if (lines[k].kind == ProofLine::not_fc)
      needed = count_[rank_of(lines[k].contacts.data(), arity_)] < 2;
    else
      for_each_subset(lines[k].contacts, arity_, [&](const std::uint32_t* g) { needed |= count_[rank_of(g, arity_)] < 2; });
    if (needed) continue;
    keep[k] = 0;
    mark(lines[k], -1);
  }
  return keep;
}

void Prover::prove_complete(std::size_t arity, const std::function<void(const ProofLine&)>& out, AnchorRange anchors) {
  const auto n = static_cast<std::uint32_t>(contacts());
  CoverCounts count(n, arity);
  std::vector<ProofLine> covers;
  ProofLine line;
  std::vector<std::uint32_t> best, s;
  auto cover_of = [&](const std::uint32_t* g) {
    // The largest support set among the planes through two of the grasp's wrenches that
    // support all of them.
    std::uint32_t w[6];
    for (std::size_t k = 0; k < arity; ++k) w[2 * k] = 2 * g[k], w[2 * k + 1] = 2 * g[k] + 1;
    const std::size_t m = 2 * arity;
    best.clear();
    std::uint32_t ba = 0, bb = 0;
    int bs = 0;
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b) {
        if (table_.parallel(w[a], w[b])) continue;
        const auto ab = table_.pair(w[a], w[b]);
        bool pos = false, neg = false;
        for (std::size_t c = 0; c < m; ++c) {
          const int sg = table_.orient(ab, w[a], w[b], w[c]);
          pos |= sg > 0;
          neg |= sg < 0;
        }
        for (const int sign : {1, -1}) {
          if ((sign > 0 && neg) || (sign < 0 && pos)) continue;
          support(w[a], w[b], sign, s);
          if (s.size() > best.size()) best.swap(s), ba = w[a], bb = w[b], bs = sign;
        }
      }
    if (bs == 0) return false;
    line.kind = ProofLine::cover;
    line.contacts = best;
    line.lambda.clear();
    core_.set_plane(ba, bb, bs, line);
    return true;
  };
  std::uint32_t g[3];
  auto visit = [&](const std::uint32_t* gr) {
    ++stats.grasps;
    if (count.proved(gr)) {
      ++stats.not_fc;
      return;
    }
    prove({gr, arity}, line);
    if (line.kind == ProofLine::fc) {
      ++stats.fc;
      out(line);
      return;
    }
    ++stats.not_fc;
    cover_of(gr);  // false (rank ≤ 1): the grasp's own not-FC line stays
    count.mark(line, 1);
    covers.push_back(line);
  };
  // The shard's grasps: those whose smallest index is one of its anchors (all of them by default).
  const std::uint32_t end = std::min(anchors.end, n);
  for (g[0] = anchors.begin; g[0] < end; ++g[0])
    for (g[1] = g[0] + 1; g[1] < n; ++g[1]) {
      if (arity == 2) {
        visit(g);
        continue;
      }
      for (g[2] = g[1] + 1; g[2] < n; ++g[2]) visit(g);
    }
  // Prune, last first: a line every grasp of which another line also proves is dropped.
  const std::vector<char> keep = count.prune(covers);
  for (std::size_t k = 0; k < covers.size(); ++k)
    if (keep[k]) {
      ++stats.cover_lines;
      out(covers[k]);
    }
}

std::vector<const ProofPartLine*> merge_complete_parts(std::uint32_t n, std::size_t arity,
                                                       const std::vector<ProofPartLine>& lines) {
  std::vector<const ProofPartLine*> out;
  std::vector<ProofLine> covers;
  std::vector<const ProofPartLine*> cover_of;
  CoverCounts count(n, arity);
  for (const auto& l : lines) {
    if (l.kind == ProofLine::fc) {
      out.push_back(&l);
      continue;
    }
    ProofLine c;
    c.kind = l.kind;
    c.contacts = l.contacts;
    count.mark(c, 1);
    covers.push_back(std::move(c));
    cover_of.push_back(&l);
  }
  const std::vector<char> keep = count.prune(covers);
  for (std::size_t k = 0; k < covers.size(); ++k)
    if (keep[k]) out.push_back(cover_of[k]);
  return out;
}

std::string Prover::json_line(const ProofLine& l) const {
  std::string s;
  if (l.kind == ProofLine::fc) {
    std::vector<Q> raw(l.lambda.size());
    for (std::size_t k = 0; k < raw.size(); ++k) raw[k] = Q(l.lambda[k]) / core_.to_raw(2 * l.contacts[k / 2] + k % 2);
    normalise_lambda(raw);
    s = "{\"basis\":[" + std::to_string(l.basis[0]) + "," + std::to_string(l.basis[1]) + "," +
        std::to_string(l.basis[2]) + "],\"fc\":true,\"grasp\":[";
    append_list(s, l.contacts, ',');
    s += "],\"lambda\":[";
    for (std::size_t k = 0; k < raw.size(); ++k) s += (k ? ",\"" : "\"") + raw[k].get_str() + "\"";
    return s + "]}";
  }
  s = l.kind == ProofLine::cover ? "{\"contacts\":[" : "{\"fc\":false,\"grasp\":[";
  append_list(s, l.contacts, ',');
  s += l.kind == ProofLine::cover ? "],\"fc\":false,\"normal\":[\"" : "],\"normal\":[\"";
  return s + l.normal[0].get_str() + "\",\"" + l.normal[1].get_str() + "\",\"" + l.normal[2].get_str() + "\"]}";
}

std::string Prover::canonical_line(const ProofLine& l) {
  std::string s;
  if (l.kind == ProofLine::fc) {
    s = "f ";
    append_list(s, l.contacts, ' ');
    for (auto b : l.basis) s += " " + std::to_string(b);
    for (const auto& z : l.lambda) s += " " + z.get_str();
    return s;
  }
  s = l.kind == ProofLine::cover ? "s " : "n ";
  s += l.normal[0].get_str() + " " + l.normal[1].get_str() + " " + l.normal[2].get_str();
  if (l.kind == ProofLine::cover) s += " " + std::to_string(l.contacts.size());
  for (auto c : l.contacts) s += " " + std::to_string(c);
  return s;
}

std::string Prover::canonical_header(std::size_t arity) const {
  return "p " + std::to_string(arity) + " " + std::to_string(contacts());
}

std::string Prover::canonical_contacts(const ContactSet& set) {
  std::string s;
  for (const auto& c : set.contacts)
    s += c.p.x.get_str() + " " + c.p.y.get_str() + " " + c.left.x.get_str() + " " + c.left.y.get_str() + " " +
         c.right.x.get_str() + " " + c.right.y.get_str() + "\n";
  return s;
}

}  // namespace exactgrasp
