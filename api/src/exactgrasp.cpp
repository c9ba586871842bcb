// The public API (exactgrasp/exactgrasp.hpp): thin calls over the exact, fast, verify and fuzz
// libraries. Nothing is decided here; every check repeats the readers' wording.
#include "exactgrasp/exactgrasp.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/wrench_table.hpp"
#include "exactgrasp/fast/double_range.hpp"
#include "exactgrasp/fast/engines.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/verify/checker.hpp"

namespace exactgrasp {

namespace {
const Where kCode{"<code>", 0, 0, ""};

Where field(const Where& where, const std::string& name) {
  Where w = where;
  w.field = w.field.empty() ? name : w.field + "." + name;
  return w;
}

double tolerance_of(const EnumerateOptions& o) {
  if (o.tolerance >= 0) return o.tolerance;
  return engine_entry(o.engine).default_tolerance;
}
}  // namespace

// ---- Numbers and contact sets ---------------------------------------------------------------

Number::Number(long long v) : q_(mpz_class(std::to_string(v))) {}
Number::Number(unsigned long long v) : q_(mpz_class(std::to_string(v))) {}

Number::Number(double v) {
  if (!std::isfinite(v)) throw InputError(kCode, "a double that is not finite (" + std::to_string(v) + ") is not a number");
  q_ = v;  // mpq_set_d: the exact binary value
}

Number::Number(std::string_view text) : q_(parse_rational(text, kCode)) {}

Contact contact(const Vec2& p, const Vec2& normal, const Q& mu, const Where& where, std::string id) {
  if (is_zero(normal)) throw InputError(field(where, "n"), "the normal (nx, ny) is the zero vector");
  if (sgn(mu) < 0) throw InputError(field(where, "mu"), "the friction coefficient mu must be >= 0, got " + to_text(mu));
  Contact c = contact_from_normal(p, normal, mu);
  c.id = std::move(id);
  c.where = where;
  return c;
}

Contact contact_edges(const Vec2& p, Vec2 left, Vec2 right, const Where& where, std::string id) {
  if (is_zero(left)) throw InputError(field(where, "edges[0]"), "the left edge (lx, ly) is the zero vector");
  if (is_zero(right)) throw InputError(field(where, "edges[1]"), "the right edge (rx, ry) is the zero vector");
  // The cone is the same set whichever edge is called left (the readers' relabelling).
  if (sgn(cross(right, left)) < 0) std::swap(left, right);
  if (const auto problem = edge_problem(left, right)) throw InputError(field(where, "edges"), *problem);
  Contact c;
  c.p = p;
  c.left = std::move(left);
  c.right = std::move(right);
  c.id = std::move(id);
  c.where = where;
  return c;
}

Contact contact(Number x, Number y, Number nx, Number ny, Number mu, std::string id) {
  return contact(Vec2{x, y}, Vec2{nx, ny}, mu, kCode, std::move(id));
}

Contact contact_edges(Number x, Number y, Number lx, Number ly, Number rx, Number ry, std::string id) {
  return contact_edges(Vec2{x, y}, Vec2{lx, ly}, Vec2{rx, ry}, kCode, std::move(id));
}

ContactSet contact_set(std::vector<Contact> contacts, std::string source) {
  ContactSet set;
  set.contacts = std::move(contacts);
  set.source = std::move(source);
  check_unique_ids(set);
  return set;
}

std::string to_text(const ContactSet& set) { return fuzz::canonical_text(set); }

// ---- Enumeration ----------------------------------------------------------------------------

EngineKind engine_from_name(std::string_view name) {
  if (const EngineEntry* e = find_engine(name)) return e->kind;
  throw InputError(Where{"<code>", 0, 0, "engine"},
                   "unknown engine '" + std::string(name) + "' (expected " + engine_names(nullptr, " or ") + ")");
}

void check_enumeration(const ContactSet& set, const EnumerateOptions& options) {
  if (std::isnan(options.tolerance))
    throw InputError(field(kCode, "tolerance"), "the tolerance is NaN (give a number >= 0, or < 0 for the default)");
  if (!engine_entry(options.engine).exact) fast::require_double_range(set);
}

void fc_triples(const ContactSet& set, const std::function<void(std::uint32_t, std::uint32_t, std::uint32_t)>& out,
                const EnumerateOptions& options) {
  check_enumeration(set, options);
  EngineInput in(set, tolerance_of(options));
  engine_entry(options.engine).triples(in, out, options.stats);
}

std::vector<Triple> fc_triples(const ContactSet& set, const EnumerateOptions& options) {
  std::vector<Triple> v;
  fc_triples(set, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { v.push_back({i, j, k}); }, options);
  return v;
}

std::vector<Pair> fc_pairs(const ContactSet& set, const EnumerateOptions& options) {
  check_enumeration(set, options);
  EngineInput in(set, tolerance_of(options));
  return engine_entry(options.engine).fc_pairs(in, options.stats);
}

void fc_pairs(const ContactSet& set, const std::function<void(std::uint32_t, std::uint32_t)>& out,
              const EnumerateOptions& options) {
  for (const auto& [j, k] : fc_pairs(set, options)) out(j, k);
}

// ---- One grasp ------------------------------------------------------------------------------

Grasp checked_grasp(const ContactSet& set, Grasp grasp, const Where& where) {
  if (grasp.empty()) throw InputError(where, "a grasp needs at least one contact index");
  for (std::size_t k = 0; k < grasp.size(); ++k) {
    const Where at = field(where, "index " + std::to_string(k + 1));
    if (grasp[k] >= set.size())
      throw InputError(at, "contact index " + std::to_string(grasp[k]) + " is out of range (the set has " +
                               std::to_string(set.size()) + " contacts, indices 0.." +
                               std::to_string(set.size() == 0 ? 0 : set.size() - 1) + ")");
    for (std::size_t l = 0; l < k; ++l)
      if (grasp[l] == grasp[k]) throw InputError(at, "contact index " + std::to_string(grasp[k]) + " is repeated");
  }
  std::sort(grasp.begin(), grasp.end());
  return grasp;
}

bool is_force_closure(const ContactSet& set, const Grasp& grasp) {
  const Grasp g = checked_grasp(set, grasp);
  return positively_spans(grasp_wrenches(set, g));
}

Margin margin(const ContactSet& set, const Grasp& grasp) {
  Margin m;
  m.value = grasp_margin(set, checked_grasp(set, grasp), &m.direction);
  return m;
}

Certificate certificate(const ContactSet& set, const Grasp& grasp) { return certify(set, checked_grasp(set, grasp)); }

std::string check(const ContactSet& set, const Certificate& cert, std::size_t claimed) {
  // The standalone checker's core decides grasps of 2 and 3 contacts (a cover: of triples unless
  // pairs are claimed); it has no other arity, so a grasp of 1 or 4+ contacts goes to the C++
  // checker.
  const std::size_t arity = claimed ? claimed : cert.cover ? 3 : cert.grasp.size();
  if (arity != 2 && arity != 3) return check_certificate(set, cert);
  for (auto c : cert.grasp)
    if (c >= set.size()) return "contact index " + std::to_string(c) + " is out of range";
  return check_certificates(set, {cert}, arity)[0];
}

// ---- Verifying another tool's list ------------------------------------------------------------

namespace {

void check_verify_options(const VerifyOptions& o) {
  if (o.arity != 2 && o.arity != 3)
    throw InputError(Where{"<code>", 0, 0, "arity"}, "a grasp list holds triples (3) or pairs (2), not " +
                                                         std::to_string(o.arity));
  if (o.index_base > 1)
    throw InputError(Where{"<code>", 0, 0, "index_base"},
                     "indices count from 0 or from 1 (--one-based), not from " + std::to_string(o.index_base));
  if (o.tolerance.band && sgn(*o.tolerance.band) < 0)
    throw InputError(Where{"<code>", 0, 0, "tolerance"},
                     "the tolerance band needs EPS >= 0 (a bound on |margin|), got " + o.tolerance.band->get_str());
}

Grasp shifted(const std::uint32_t* g, std::size_t arity, unsigned base) {
  Grasp out(g, g + arity);
  for (auto& c : out) c += base;
  return out;
}

// The steps of `exactgrasp verify` (cli/cmd_verify.cpp) and the content of its report
// (verify/report_writer.cpp), as data. `feed(add)` calls add(indices, line) for every listed
// grasp (ascending 0-based indices); it is called a second time only if `one_pass` is false and
// an FC grasp is listed twice (to name its first line).
template <class Feed>
VerifyResult run_verification(const ContactSet& set, const VerifyOptions& o, bool one_pass, Feed&& feed) {
  const std::size_t arity = o.arity;
  const unsigned base = o.index_base;
  Verification v(set, arity, o.max_explained);
  v.set_subset(o.subset);
  v.set_one_pass(one_pass);
  std::vector<ListedGrasp> listed;
  feed([&](const std::uint32_t* g, std::uint64_t line) {
    v.add(g, line);
    if (o.margins) listed.push_back({Grasp(g, g + arity), line});
  });
  v.finish();
  v.apply_tolerance(o.tolerance);
  if (v.wants_second_pass()) feed([&](const std::uint32_t* g, std::uint64_t line) { v.note_line(g, line); });

  VerifyResult result;
  result.counts = v.counts();
  result.subset = v.subset();
  result.tolerance = v.tolerance();
  result.index_base = base;
  result.duplicates = v.duplicates();
  for (auto& d : result.duplicates) d.grasp = shifted(d.grasp.data(), arity, base);
  for_each_reported_difference(v, [&](const std::uint32_t* g, bool missing, std::uint64_t line, bool tolerated) {
    VerifiedDifference d;
    d.grasp = shifted(g, arity, base);
    d.missing = missing;
    d.tolerated = tolerated;
    d.line = line;
    if (result.differences.size() < o.max_explained) {
      const Grasp grasp(g, g + arity);
      d.explained = true;
      d.explanation = explain_grasp(set, grasp, base);
      d.certificate = certify(set, grasp);
      result.summary.add(d.explanation, missing, tolerated);
    } else {
      ++result.summary.unexplained;
    }
    result.differences.push_back(std::move(d));
  });
  if (o.margins) {
    std::vector<Q> m;
    m.reserve(listed.size());
    for (const auto& l : listed) {
      m.push_back(grasp_margin(set, l.grasp));
      result.margins.push_back({shifted(l.grasp.data(), arity, base), l.line, m.back()});
    }
    result.ranking = ranking_text(m, listed);
    result.ranked = result.ranking.rfind("descending", 0) == 0;
  }
  return result;
}

ReportFormat list_format(const ContactSet& set, const VerifyOptions& o, ReportFormat format) {
  check_verify_options(o);
  format.arity = o.arity;
  format.one_based = o.index_base == 1;
  if (format.ids && format.one_based)
    throw InputError(Where{"<code>", 0, 0, "ids"}, "ids and one-based indices exclude each other");
  if (format.ids && std::none_of(set.contacts.begin(), set.contacts.end(), [](const Contact& c) { return !c.id.empty(); }))
    throw InputError(Where{"<code>", 0, 0, "ids"}, "ids: no contact of the contact set has an id");
  return format;
}

}  // namespace

VerifyResult verify(const ContactSet& set, const std::vector<Grasp>& reported, const VerifyOptions& options) {
  check_verify_options(options);
  const unsigned base = options.index_base;
  std::vector<Grasp> grasps;
  grasps.reserve(reported.size());
  for (std::size_t r = 0; r < reported.size(); ++r) {
    const Where at{"<reported>", r + 1, 0, ""};
    if (reported[r].size() != options.arity)
      throw InputError(at, "a grasp of " + std::to_string(reported[r].size()) + " indices where " +
                               std::to_string(options.arity) + " were expected");
    Grasp g = reported[r];
    if (base) {  // 1-based: checked in the list's numbering, then shifted
      for (std::size_t k = 0; k < g.size(); ++k) {
        const Where index_at = field(at, "index " + std::to_string(k + 1));
        if (g[k] == 0 || g[k] > set.size())
          throw InputError(index_at, "contact index " + std::to_string(g[k]) + " is out of range (the set has " +
                                         std::to_string(set.size()) + " contacts, 1-based indices 1.." +
                                         std::to_string(set.size()) + ")");
        for (std::size_t l = 0; l < k; ++l)
          if (g[l] == g[k]) throw InputError(index_at, "contact index " + std::to_string(g[k]) + " is repeated");
      }
      for (auto& c : g) --c;
    }
    grasps.push_back(checked_grasp(set, std::move(g), at));
  }
  return run_verification(set, options, true, [&](const auto& add) {
    for (std::size_t r = 0; r < grasps.size(); ++r) add(grasps[r].data(), r + 1);
  });
}

VerifyResult verify_text(const ContactSet& set, std::string_view text, const std::string& name,
                         const VerifyOptions& options, ReportFormat format) {
  format = list_format(set, options, format);
  return run_verification(set, options, false, [&](const auto& add) {
    ReportReader reader(text, name, set, format);
    while (reader.next()) add(reader.indices(), reader.line());
  });
}

VerifyResult verify_file(const ContactSet& set, const std::string& path, const VerifyOptions& options,
                         ReportFormat format) {
  format = list_format(set, options, format);
  // As the command line: a regular file is read twice if needed, anything else (a pipe) once.
  std::error_code ec;
  const bool one_pass = !std::filesystem::is_regular_file(path, ec);
  return run_verification(set, options, one_pass, [&](const auto& add) {
    ReportReader reader(path, set, format);
    while (reader.next()) add(reader.indices(), reader.line());
  });
}

// ---- Fuzz generators ----------------------------------------------------------------------------

std::vector<std::string> family_names() {
  std::vector<std::string> names;
  for (const auto& f : fuzz::families()) names.push_back(f.name);
  return names;
}

fuzz::Generated generate(std::string_view family, std::uint64_t seed, const fuzz::GenOptions& options) {
  const fuzz::Family* f = fuzz::find_family(family);
  if (!f) {
    std::string known;
    for (const auto& name : family_names()) known += (known.empty() ? "" : ", ") + name;
    throw InputError(Where{"<code>", 0, 0, "family"}, "unknown family '" + std::string(family) + "' (known: " + known + ")");
  }
  fuzz::Rng rng(seed);
  return fuzz::generate(*f, rng, options);
}

}  // namespace exactgrasp
