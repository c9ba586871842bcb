// exactgrasp suite: the frozen, versioned degenerate-case conformance suite (docs/suite.md).
//
// A version (suite/v1) is a directory: `manifest` (one line per case: name, size, list lengths,
// tags), `SHA256SUMS` (sha256sum's format, every other file of the version) and cases/NAME.{txt,
// triples,pairs,triples.proof,pairs.proof}. The digest of a version is the SHA-256 of its
// SHA256SUMS; it is pinned below, so a changed case, a changed sum or an unlisted file is refused
// when the suite is loaded. `suite build` makes a version from the generators (fuzz/), the
// regression corpus (tests/regression) and the seed errata cases, byte for byte reproducibly;
// `suite run` scores a tool on it with fuzz --against's machinery (fuzz/engines.hpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "grasp_options.hpp"
#include "sha256.h"
#include "exactgrasp/exact/explain.hpp"
#include "exactgrasp/exact/conditions_stats.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fast/double_range.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/fuzz/engines.hpp"
#include "exactgrasp/fuzz/generators.hpp"
#include "exactgrasp/verify/draw.hpp"
#include "exactgrasp/verify/prover.hpp"

#ifndef EXACTGRASP_SOURCE_SUITE_DIR
#define EXACTGRASP_SOURCE_SUITE_DIR ""
#endif

namespace exactgrasp::cli {
namespace {

namespace fs = std::filesystem;

// The digest of every frozen version: the SHA-256 of its SHA256SUMS. A later version adds a row;
// a row never changes (a version's cases are never changed, only added to in a new version).
struct PinnedVersion {
  const char* version;
  const char* digest;
};
constexpr PinnedVersion kPinned[] = {
    {"v1", "07c050ffaf3bc84d221253b04a5c5808dfec7926492fc86754f8c17c95a19e29"},
};
constexpr const char* kLatest = "v1";
// The seed of every generated case of v1 (fuzz::case_seed(kSeed, index)).
constexpr std::uint64_t kSeed = 20261218;

// The file extensions of a case, in the order they are listed.
constexpr const char* kCaseFiles[] = {".txt", ".triples", ".pairs", ".triples.proof", ".pairs.proof"};

// SHA-256 of bytes, 64 lowercase hex digits (proofcheck/sha256.c, as `sha256sum`).
std::string sha256_hex(std::string_view bytes) {
  eg_sha256 s;
  eg_sha256_init(&s);
  eg_sha256_add(&s, bytes.data(), bytes.size());
  char hex[65];
  eg_sha256_hex(&s, hex);
  return std::string(hex, 64);
}

// ---- Tags: what a case contains, decided exactly ---------------------------------------------

// Whether a contact's inward normal (the bisector of its edges) is axis-aligned: for the x axis,
// l.x/|l| = -r.x/|r|, i.e. opposite signs (or both 0) and l.x^2 |r|^2 = r.x^2 |l|^2; likewise y.
bool axis_normal(const Contact& c) {
  const Q ll = dot(c.left, c.left), rr = dot(c.right, c.right);
  auto zero_component = [&](const Q& l, const Q& r) {
    return sgn(l) == -sgn(r) && l * l * rr == r * r * ll;
  };
  return zero_component(c.left.x, c.right.x) || zero_component(c.left.y, c.right.y);
}

// The degeneracies present in a set, each an exact fact: frictionless and right-angle cones,
// axis normals, shared positions, a cone edge's line through another contact, parallel or
// antipodal boundary wrenches, a wrench on another contact's anchor plane, torque-free wrenches.
std::vector<std::string> degeneracy_tags(const ContactSet& set) {
  std::set<std::string> t;
  const std::size_t n = set.size();
  const std::vector<Wrench> w = boundary_wrenches(set);
  for (std::size_t c = 0; c < n; ++c) {
    const Contact& k = set.contacts[c];
    if (sgn(cross(k.left, k.right)) == 0) t.insert("mu0");
    else if (sgn(dot(k.left, k.right)) == 0) t.insert("mu1");
    if (axis_normal(k)) t.insert("axis-normal");
    for (std::size_t d = 0; d < n; ++d) {
      if (d == c) continue;
      const Vec2 v{set.contacts[d].p.x - k.p.x, set.contacts[d].p.y - k.p.y};
      if (sgn(v.x) == 0 && sgn(v.y) == 0) {
        t.insert("shared-position");
        continue;
      }
      if (sgn(cross(k.left, v)) == 0 || sgn(cross(k.right, v)) == 0) t.insert("edge-through-contact");
    }
  }
  for (std::size_t a = 0; a < w.size(); ++a) {
    if (sgn(w[a].t) == 0) t.insert("torque-zero");
    for (std::size_t b = a + 1; b < w.size(); ++b) {
      if (a / 2 == b / 2) continue;
      if (is_zero(cross(w[a], w[b]))) t.insert(sgn(dot(w[a], w[b])) < 0 ? "antipodal-wrenches" : "parallel-wrenches");
    }
  }
  for (std::size_t c = 0; c < n; ++c) {
    const Wrench plane = cross(w[2 * c], w[2 * c + 1]);
    if (is_zero(plane)) continue;
    for (std::size_t b = 0; b < w.size(); ++b)
      if (b / 2 != c && sgn(dot(plane, w[b])) == 0) {
        t.insert("anchor-plane");
        break;
      }
  }
  return {t.begin(), t.end()};
}

// How many of a case's FC triples (in list order) its decides: tags look at; 0: every one. v1's
// manifest was built (and is frozen) with the first 32; a later version's looks at all of them
// (docs/suite.md "Tags": a version never changes, so v1's stay as built).
constexpr std::size_t kV1DecidesTriples = 32;
constexpr std::size_t kEveryTriple = 0;

// The decides: limit a version's manifest is built with: v1's 32, every triple from v2 on.
std::size_t decides_limit(std::string_view version) { return version == "v1" ? kV1DecidesTriples : kEveryTriple; }

// "decides:LABEL" for every thesis case condition that makes one of the first `limit` FC triples
// (0: of every FC triple) FC (exact/explain.hpp), "decides:none" when the set has no FC triple.
std::vector<std::string> decides_tags(const ContactSet& set, const std::vector<fuzz::Triple>& triples, std::size_t limit) {
  std::set<std::string> t;
  for (std::size_t x = 0; x < triples.size() && (limit == kEveryTriple || x < limit); ++x) {
    const Explanation e = explain_triple(set, triples[x][0], triples[x][1], triples[x][2]);
    for (const auto& h : e.holding) {
      std::string l = label(h.kind);  // "(a)" -> "a": a tag a shell need not quote
      l.erase(std::remove_if(l.begin(), l.end(), [](char ch) { return ch == '(' || ch == ')'; }), l.end());
      t.insert("decides:" + l);
    }
  }
  if (triples.empty()) t.insert("decides:none");
  return {t.begin(), t.end()};
}

std::string size_tag(std::size_t n) { return n <= 8 ? "n:3-8" : n <= 32 ? "n:9-32" : "n:33+"; }

// ---- Building a version ----------------------------------------------------------------------

// How one case is made: its set and what the recipe knows of it.
struct Recipe {
  std::string label;              // the case name's prefix
  ContactSet set;
  std::vector<std::string> tags;  // what the recipe knows (source, family, offsets, magnitudes)
};

// Positions times `factor` (edges kept): the FC sets stay the same (the torque axis is scaled).
ContactSet scaled(ContactSet set, const Q& factor) {
  for (auto& c : set.contacts) c.p = {c.p.x * factor, c.p.y * factor};
  return set;
}

// A contact of integers: position, left edge, right edge (docs/seed-errata.md's notation).
Contact errata_contact(long px, long py, long lx, long ly, long rx, long ry) {
  Contact c;
  c.p = {Q(px), Q(py)};
  c.left = {Q(lx), Q(ly)};
  c.right = {Q(rx), Q(ry)};
  return c;
}

// The generator families v1 was built from, in their order then (the exact ones, then each one's
// near- copy): families added later (filter-limits, incidences) are not in v1, whose cases
// stay byte-identical; a later version may take them.
const std::vector<const fuzz::Family*>& v1_families() {
  static const std::vector<const fuzz::Family*> list = [] {
    static const char* const names[] = {"a1", "b1ii", "a3", "a4", "edge-line", "anchor-plane", "anchor-infinity",
                                        "origin", "equal-alpha", "equal-beta", "parallel", "duplicates", "mu0",
                                        "line-of-action", "rectangle", "lshape", "polygon", "circle", "small-int",
                                        "generic"};
    std::vector<const fuzz::Family*> v;
    for (const char* prefix : {"", "near-"})
      for (const char* name : names) {
        const fuzz::Family* f = fuzz::find_family(std::string(prefix) + name);
        if (!f) throw std::logic_error(std::string("suite v1: no generator family ") + prefix + name);
        v.push_back(f);
      }
    return v;
  }();
  return list;
}

// Every case of v1, in a fixed order: generated from fixed seeds, so the same on every machine.
std::vector<Recipe> v1_recipes(const std::string& source_dir) {
  std::vector<Recipe> out;
  std::vector<const fuzz::Family*> exact_families;
  for (const fuzz::Family* f : v1_families())
    if (!f->near) exact_families.push_back(f);
  std::uint64_t index = 0;
  auto generate = [&](const fuzz::Family& f, std::size_t min_n, std::size_t max_n, fuzz::Rng& rng) {
    fuzz::GenOptions gen;
    gen.min_n = min_n;
    gen.max_n = max_n;
    return fuzz::generate(f, rng, gen);
  };
  // 1. Every family, exact and near (the 2^-30 .. 2^-60 offsets), small and medium sizes.
  for (const fuzz::Family* fp : v1_families()) {
    const fuzz::Family& f = *fp;
    const int small = f.near ? 10 : 20, medium = f.near ? 2 : 5;
    for (int k = 0; k < small + medium; ++k) {
      fuzz::Rng rng(fuzz::case_seed(kSeed, index++));
      const fuzz::Generated g = k < small ? generate(f, 3, 8, rng) : generate(f, 9, 16, rng);
      Recipe r{f.name, g.set, {"source:generator", "family:" + (f.near ? f.base : f.name)}};
      if (g.near_bits) r.tags.push_back("near:2^-" + std::to_string(g.near_bits));
      out.push_back(std::move(r));
    }
  }
  // 2. Near-boundary sets at offsets 1e-9 .. 1e-15 (2^-bits, bits = ceil(d log2 10)), either side.
  const int bits[] = {30, 33, 37, 40, 43, 47, 50};
  for (const fuzz::Family* f : exact_families)
    for (int b = 0; b < 7; ++b) {
      fuzz::Rng rng(fuzz::case_seed(kSeed, index++));
      const fuzz::Generated g = generate(*f, 3, 8, rng);
      const fuzz::Generated near = fuzz::near_copy(g, rng, bits[b], b % 2 ? 1 : -1);
      out.push_back({"near-" + f->name,
                     near.set,
                     {"source:generator", "family:" + f->name, "offset:1e-" + std::to_string(9 + b),
                      "near:2^-" + std::to_string(bits[b])}});
    }
  // 3. Magnitudes 10^300 and 10^-300 (positions scaled: the FC sets are the scaled sets' too).
  Q big(1);
  for (int k = 0; k < 300; ++k) big *= 10;
  for (const fuzz::Family* f : exact_families)
    for (int s = 0; s < 2; ++s) {
      fuzz::Rng rng(fuzz::case_seed(kSeed, index++));
      const fuzz::Generated g = generate(*f, 3, 8, rng);
      out.push_back({f->name + (s ? "-e-300" : "-e+300"), scaled(g.set, s ? Q(1) / big : big),
                     {"source:generator", "family:" + f->name, s ? "magnitude:1e-300" : "magnitude:1e+300"}});
    }
  // 4. Grids: every grid point of a rectangle's boundary, axis normals, μ 0, 1/2, 1 and 2; two
  //    large frictionless grids (no FC triple at all: n in the hundreds, small proofs).
  const Q mus[] = {Q(0), Q(1, 2), Q(1), Q(2)};
  for (const Q& mu : mus)
    for (const auto& [w, h, per] : {std::array<int, 3>{1, 1, 2}, {2, 1, 2}, {3, 2, 1}, {2, 2, 2}})
      out.push_back({"grid", fuzz::grid_rectangle(w, h, per, mu), {"source:grid", "family:grid", "grid"}});
  for (const auto& [w, h, per] : {std::array<int, 3>{20, 20, 2}, {40, 40, 2}})
    out.push_back({"grid", fuzz::grid_rectangle(w, h, per, Q(0)), {"source:grid", "family:grid", "grid", "large"}});
  // 5. Shared positions: issue 21's colocated anchors with cone edges through the other contacts.
  for (std::size_t t = 1; t <= 4; ++t)
    for (bool anti : {false, true})
      out.push_back({"colocated", fuzz::colocated_edge_lines(t, anti), {"source:colocated", "family:colocated"}});
  out.push_back({"colocated", fuzz::colocated_edge_lines(100, false), {"source:colocated", "family:colocated", "large"}});
  out.push_back({"colocated", fuzz::colocated_edge_lines(12, true), {"source:colocated", "family:colocated", "large"}});
  // 6. The seed errata (docs/seed-errata.md): each the smallest configuration of one erratum.
  const struct {
    const char* id;
    std::array<long, 6> c[3];
  } errata[] = {
      {"E1-missed", {{0, 0, 1, 0, 1, 0}, {-1, -1, 0, -1, -1, 0}, {0, -1, 1, 1, 1, -1}}},
      {"E1-unsound", {{0, 0, 1, 0, 1, 0}, {-1, 0, 0, -1, -1, 0}, {0, 1, 0, 1, 1, 1}}},
      {"E1-unsound-b1ii", {{0, 0, 1, 0, 1, 0}, {-1, -1, -1, 1, 1, 1}, {-1, 1, -1, -1, -1, 1}}},
      {"E2-unsound", {{0, 0, 1, 0, 1, 0}, {-1, -1, 1, 1, 1, 0}, {0, -1, -1, 0, 0, 1}}},
      {"E2-missed", {{0, 0, 1, 0, 1, 0}, {-1, -1, 0, 1, 1, 1}, {1, 1, -1, -1, -1, 1}}},
      {"E3-missed", {{0, 0, 1, 1, 1, 0}, {-1, -1, 0, -1, -1, -1}, {-1, 0, -1, 0, 0, 1}}},
  };
  for (const auto& e : errata) {
    ContactSet set;
    for (const auto& c : e.c) set.contacts.push_back(errata_contact(c[0], c[1], c[2], c[3], c[4], c[5]));
    const std::string id = e.id;
    out.push_back({"errata-" + id, set, {"source:errata", "family:errata", "erratum:" + id.substr(0, 2)}});
  }
  // 7. The regression corpus (tests/regression), every case as it is.
  const std::string reg = source_dir + "/tests/regression";
  const auto names = fuzz::corpus_cases(reg);
  if (names.empty()) throw InputError(Where{reg, 0, 0, ""}, "no regression cases here (give --source SRC, the source tree)");
  for (const auto& name : names) {
    const std::string fam = name.substr(0, name.rfind('-'));
    out.push_back({"reg-" + fam, read_contact_file(reg + "/" + name + ".json"),
                   {"source:regression", "family:" + (fam.rfind("near-", 0) == 0 ? fam.substr(5) : fam)}});
  }
  return out;
}

// A case as built: its name and the bytes of its files and manifest line.
struct BuiltCase {
  std::string name;
  std::string files[5];  // the bytes of kCaseFiles
  std::string manifest_line;
};

// One case's files: the canonical contact text (read back, so that the lists are those of the
// file a tool reads), the exact FC triples and pairs, complete canonical proofs of both, tags
// (decides: on the first `decides_triples` FC triples, 0: on every one).
BuiltCase build_case(const Recipe& r, std::size_t decides_triples) {
  BuiltCase b;
  b.files[0] = Prover::canonical_contacts(r.set);
  const ContactSet set = read_contacts(b.files[0], r.label + ".txt");
  b.name = r.label + "-" + fuzz::hex16(fuzz::content_hash(fuzz::canonical_json(set)));
  const WrenchTable table(set);
  const std::vector<fuzz::Triple> triples = fuzz::exact_triples(table);
  const std::vector<fuzz::Pair> pairs = fuzz::exact_pairs(table);
  b.files[1] = fuzz::format_triples(triples);
  b.files[2] = fuzz::format_pairs(pairs);
  Prover prover(set);
  for (std::size_t arity : {3, 2}) {
    std::string& proof = b.files[arity == 3 ? 3 : 4];
    proof = prover.canonical_header(arity) + "\n";
    prover.prove_complete(arity, [&](const ProofLine& l) { (proof += Prover::canonical_line(l)) += '\n'; });
  }
  std::vector<std::string> tags = r.tags;
  for (const auto& more : {degeneracy_tags(set), decides_tags(set, triples, decides_triples)}) tags.insert(tags.end(), more.begin(), more.end());
  tags.push_back(size_tag(set.size()));
  if (triples.empty()) tags.push_back("no-fc-triple");
  if (pairs.empty()) tags.push_back("no-fc-pair");
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  std::string joined;
  for (const auto& t : tags) joined += (joined.empty() ? "" : ",") + t;
  b.manifest_line = b.name + " n=" + std::to_string(set.size()) + " triples=" + std::to_string(triples.size()) +
                    " pairs=" + std::to_string(pairs.size()) + " tags=" + joined;
  return b;
}

// Writes the files of `cases` into DIR (a version directory): cases/, manifest, SHA256SUMS.
// Returns the digest.
std::string write_version(const std::string& dir, const std::string& version, std::vector<BuiltCase>& cases) {
  std::sort(cases.begin(), cases.end(), [](const BuiltCase& a, const BuiltCase& b) { return a.name < b.name; });
  std::error_code ec;
  fs::create_directories(dir + "/cases", ec);
  if (ec) throw OutputError("cannot create directory '" + dir + "/cases': " + ec.message());
  std::map<std::string, std::string> sums;  // path in the version -> sha256
  std::string manifest = "exactgrasp suite " + version + "\n";
  for (const auto& c : cases) {
    for (std::size_t k = 0; k < 5; ++k) {
      const std::string rel = "cases/" + c.name + kCaseFiles[k];
      write_file_atomic(dir + "/" + rel, c.files[k]);
      sums[rel] = sha256_hex(c.files[k]);
    }
    manifest += c.manifest_line + "\n";
  }
  write_file_atomic(dir + "/manifest", manifest);
  sums["manifest"] = sha256_hex(manifest);
  std::string list;
  for (const auto& [path, sum] : sums) list += sum + "  " + path + "\n";
  write_file_atomic(dir + "/SHA256SUMS", list);
  return sha256_hex(list);
}

// ---- Loading a version -------------------------------------------------------------------------

// A manifest line, parsed.
struct SuiteCase {
  std::string name;
  std::size_t n = 0, triples = 0, pairs = 0;
  std::vector<std::string> tags;
  std::string family() const {
    for (const auto& t : tags)
      if (t.rfind("family:", 0) == 0) return t.substr(7);
    return "";
  }
};

// A loaded (checked) version.
struct Suite {
  std::string dir;  // the version directory
  std::string version, digest;
  std::vector<SuiteCase> cases;
  std::string path(const SuiteCase& c, const char* ext) const { return dir + "/cases/" + c.name + ext; }
};

// The directory that holds the versions: --suite-dir, $EXACTGRASP_SUITE_DIR, the installed
// share/exactgrasp/suite beside the executable's bin/, then the source tree it was built from.
std::string suite_root(const Args& args) {
  if (auto d = args.value("--suite-dir")) return *d;
  if (const char* e = std::getenv("EXACTGRASP_SUITE_DIR"); e && *e) return e;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "exactgrasp" / "suite";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return EXACTGRASP_SOURCE_SUITE_DIR;
}

// --version V (default the latest), a pinned version; else a UsageError.
std::string version_option(const Args& args) {
  const std::string v = args.value("--version").value_or(kLatest);
  for (const auto& p : kPinned)
    if (v == p.version) return v;
  throw UsageError("unknown suite version '" + v + "' (known: v1)");
}

// Loads and checks a version: the SHA-256 of SHA256SUMS must be the pinned digest, every file it
// lists must have its sum, and cases/ must hold no other file. Any difference is an InputError
// naming the file (exit 2).
Suite load_suite(const Args& args) {
  Suite s;
  s.version = version_option(args);
  const std::string root = suite_root(args);
  s.dir = root + "/" + s.version;
  const std::string sums_path = s.dir + "/SHA256SUMS";
  const std::string sums = read_file(sums_path);
  s.digest = sha256_hex(sums);
  std::string pinned;
  for (const auto& p : kPinned)
    if (s.version == p.version) pinned = p.digest;
  if (s.digest != pinned)
    throw InputError(Where{sums_path, 0, 0, ""}, "its sha256 is " + s.digest + ", not the digest of suite " + s.version +
                                                     " (" + pinned + "): this is not the frozen suite " + s.version);
  std::set<std::string> listed;
  std::size_t line_no = 0;
  std::istringstream in(sums);
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.size() < 67 || line.compare(64, 2, "  ") != 0)
      throw InputError(Where{sums_path, line_no, 1, ""}, "not a 'SHA256  PATH' line");
    const std::string rel = line.substr(66), sum = line.substr(0, 64);
    if (rel.find("..") != std::string::npos || rel.front() == '/')
      throw InputError(Where{sums_path, line_no, 67, "path"}, "a path outside the suite");
    const std::string path = s.dir + "/" + rel;
    const std::string got = sha256_hex(read_file(path));
    if (got != sum)
      throw InputError(Where{path, 0, 0, ""}, "its sha256 is " + got + ", SHA256SUMS line " + std::to_string(line_no) +
                                                  " says " + sum + ": the file was changed (suite " + s.version +
                                                  " is frozen)");
    listed.insert(rel);
  }
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(s.dir + "/cases", ec)) {
    const std::string rel = "cases/" + e.path().filename().string();
    if (!listed.count(rel))
      throw InputError(Where{s.dir + "/" + rel, 0, 0, ""}, "a file SHA256SUMS does not list (suite " + s.version +
                                                           " is frozen)");
  }
  if (ec) throw InputError(Where{s.dir + "/cases", 0, 0, ""}, "cannot list: " + ec.message());
  // The manifest (its sum was checked above).
  const std::string manifest_path = s.dir + "/manifest";
  std::istringstream m(read_file(manifest_path));
  line_no = 0;
  while (std::getline(m, line)) {
    ++line_no;
    if (line_no == 1) {
      if (line != "exactgrasp suite " + s.version) throw InputError(Where{manifest_path, 1, 1, ""}, "not a suite " + s.version + " manifest");
      continue;
    }
    SuiteCase c;
    std::istringstream f(line);
    std::string field;
    f >> c.name;
    while (f >> field) {
      const auto eq = field.find('=');
      const std::string key = field.substr(0, eq), value = eq == std::string::npos ? "" : field.substr(eq + 1);
      if (key == "n") c.n = std::stoul(value);
      else if (key == "triples") c.triples = std::stoul(value);
      else if (key == "pairs") c.pairs = std::stoul(value);
      else if (key == "tags") {
        std::size_t pos = 0;
        while (pos < value.size()) {
          std::size_t end = value.find(',', pos);
          if (end == std::string::npos) end = value.size();
          c.tags.push_back(value.substr(pos, end - pos));
          pos = end + 1;
        }
      }
    }
    s.cases.push_back(std::move(c));
  }
  return s;
}

// The cases selected by --tags T[,T...] (every one of them) and --case NAME[,NAME...].
std::vector<const SuiteCase*> select_cases(const Suite& s, const Args& args) {
  auto split = [](const std::string& text) {
    std::vector<std::string> v;
    std::size_t pos = 0;
    while (pos <= text.size()) {
      std::size_t end = text.find(',', pos);
      if (end == std::string::npos) end = text.size();
      if (end > pos) v.push_back(text.substr(pos, end - pos));
      pos = end + 1;
    }
    return v;
  };
  const auto tags = split(args.value("--tags").value_or(""));
  const auto names = split(args.value("--case").value_or(""));
  for (const auto& n : names)
    if (std::none_of(s.cases.begin(), s.cases.end(), [&](const SuiteCase& c) { return c.name == n; }))
      throw UsageError("--case: suite " + s.version + " has no case '" + n + "' (see 'exactgrasp suite list')");
  std::vector<const SuiteCase*> out;
  for (const auto& c : s.cases) {
    if (!names.empty() && std::find(names.begin(), names.end(), c.name) == names.end()) continue;
    if (std::all_of(tags.begin(), tags.end(),
                    [&](const std::string& t) { return std::find(c.tags.begin(), c.tags.end(), t) != c.tags.end(); }))
      out.push_back(&c);
  }
  if (out.empty()) throw UsageError("no case of suite " + s.version + " has every tag of --tags (see 'exactgrasp suite list')");
  return out;
}

// The case's manifest line: `NAME n=N triples=T pairs=P tags=T1,T2,...`.
std::string manifest_text(const SuiteCase& c) {
  std::string t;
  for (const auto& x : c.tags) t += (t.empty() ? "" : ",") + x;
  return c.name + " n=" + std::to_string(c.n) + " triples=" + std::to_string(c.triples) +
         " pairs=" + std::to_string(c.pairs) + " tags=" + t;
}

// ---- Running a tool on the suite ---------------------------------------------------------------

// The outcomes of a case (docs/suite.md), in report order.
enum class Outcome { pass, fail, tolerated, timeout, crash };
constexpr const char* kOutcomes[] = {"pass", "fail", "tolerated", "timeout", "crash"};

// One case's score.
struct CaseResult {
  const SuiteCase* c = nullptr;
  Outcome outcome = Outcome::pass;
  double seconds = 0;
  std::string message;               // fail: "missing M extra E"; timeout/crash: what happened
  std::vector<std::string> reasons;  // fail: verify's reason and margin for the first differences
  std::size_t missing = 0, extra = 0, tolerated = 0, duplicates = 0;
};

// Cases per outcome.
struct Counts {
  std::size_t by[5] = {0, 0, 0, 0, 0};
  std::size_t total() const { return by[0] + by[1] + by[2] + by[3] + by[4]; }
};

// The score of one case: the target's answer ("cmd") against the suite's lists ("expected"),
// compared by fuzz::compare (duplicates and the tolerance band as fuzz --against counts them).
CaseResult score_case(const Suite& s, const SuiteCase& c, const fuzz::Engines& engines, bool pairs,
                      unsigned base, const std::string& scratch) {
  CaseResult r;
  r.c = &c;
  const ContactSet set = read_contact_file(s.path(c, ".txt"));
  fuzz::Answer expected;
  const GraspList list = read_grasp_file(s.path(c, pairs ? ".pairs" : ".triples"), pairs ? 2 : 3, set.size());
  for (const auto& g : list.grasps) {
    if (pairs) expected.pairs.push_back({g.indices[0], g.indices[1]});
    else expected.triples.push_back({g.indices[0], g.indices[1], g.indices[2]});
  }
  expected.has_pairs = pairs;
  fuzz::CaseContext ctx(set, scratch);
  ctx.answers.emplace("expected", std::move(expected));
  const auto t0 = std::chrono::steady_clock::now();
  const fuzz::Difference d = fuzz::compare(fuzz::PairSpec{"cmd", "expected", true}, engines, ctx);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.tolerated = d.tolerated();
  r.duplicates = d.duplicates.size();
  const std::string why = d.message.rfind("cmd: ", 0) == 0 ? d.message.substr(5) : d.message;
  if (d.status == fuzz::Answer::Status::timeout) {
    r.outcome = Outcome::timeout;
    r.message = why;
    return r;
  }
  if (d.status == fuzz::Answer::Status::failed) {
    r.outcome = Outcome::crash;
    r.message = why;
    return r;
  }
  if (d.status == fuzz::Answer::Status::unparsable) {
    r.outcome = Outcome::fail;
    r.message = "unreadable output: " + why;
    return r;
  }
  r.missing = d.missing.size() + d.missing_pairs.size();
  r.extra = d.extra.size() + d.extra_pairs.size();
  if (r.missing + r.extra == 0) {
    r.outcome = r.tolerated ? Outcome::tolerated : Outcome::pass;
    if (r.tolerated) r.message = "tolerated " + std::to_string(r.tolerated);
    return r;
  }
  r.outcome = Outcome::fail;
  r.message = "missing " + std::to_string(r.missing) + " extra " + std::to_string(r.extra);
  // verify's reasons for the first differences, numbered as the tool numbers contacts.
  auto explain = [&](const char* kind, std::span<const std::uint32_t> g) {
    if (r.reasons.size() >= 3) return;
    const GraspExplanation e = explain_grasp(set, Grasp(g.begin(), g.end()), base);
    std::string grasp;
    for (auto i : g) grasp += (grasp.empty() ? "" : " ") + std::to_string(i + base);
    r.reasons.push_back(std::string(kind) + " " + grasp + ": reason " + e.key + ": " + e.reason + "; margin " +
                        e.margin.get_str() + " (~" + to_decimal(e.margin) + ")");
  };
  for (const auto& g : d.missing) explain("missing", g);
  for (const auto& g : d.extra) explain("extra", g);
  for (const auto& g : d.missing_pairs) explain("missing", g);
  for (const auto& g : d.extra_pairs) explain("extra", g);
  return r;
}

// x with `digits` decimals (seconds in reports).
std::string fixed(double x, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

// The scorecard as JUnit XML (the structure Jenkins, GitLab and GitHub reporters read; checked
// with xmllint against tests/suite/junit.xsd): one testsuite per family, one testcase per case;
// fail is <failure>, timeout and crash are <error>, tolerated passes with a <system-out> note.
std::string junit_xml(const Suite& s, const std::string& target, const std::vector<CaseResult>& results,
                      const std::string& timestamp) {
  std::map<std::string, std::vector<const CaseResult*>> families;
  for (const auto& r : results) families[r.c->family()].push_back(&r);
  Counts all;
  double total = 0;
  for (const auto& r : results) ++all.by[static_cast<int>(r.outcome)], total += r.seconds;
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"exactgrasp suite " + s.version + "\" tests=\"" + std::to_string(results.size()) +
       "\" failures=\"" + std::to_string(all.by[1]) + "\" errors=\"" + std::to_string(all.by[3] + all.by[4]) +
       "\" time=\"" + fixed(total) + "\">\n";
  char host[256] = "localhost";
  ::gethostname(host, sizeof host - 1);
  for (const auto& [fam, rs] : families) {
    Counts c;
    double t = 0;
    for (const auto* r : rs) ++c.by[static_cast<int>(r->outcome)], t += r->seconds;
    x += "  <testsuite name=\"suite-" + s.version + "." + xml_escape(fam) + "\" tests=\"" + std::to_string(rs.size()) +
         "\" failures=\"" + std::to_string(c.by[1]) + "\" errors=\"" + std::to_string(c.by[3] + c.by[4]) +
         "\" skipped=\"0\" time=\"" + fixed(t) + "\" timestamp=\"" + timestamp + "\" hostname=\"" + xml_escape(host) +
         "\">\n";
    x += "    <properties>\n      <property name=\"suite\" value=\"" + s.version + "\"/>\n      <property name=\"digest\" value=\"" +
         s.digest + "\"/>\n      <property name=\"target\" value=\"" + xml_escape(target) + "\"/>\n    </properties>\n";
    for (const auto* r : rs) {
      x += "    <testcase name=\"" + xml_escape(r->c->name) + "\" classname=\"suite-" + s.version + "." + xml_escape(fam) +
           "\" time=\"" + fixed(r->seconds) + "\"";
      if (r->outcome == Outcome::pass) {
        x += "/>\n";
        continue;
      }
      x += ">\n";
      std::string body = xml_escape(r->message);  // escaped line by line: the newlines stay
      for (const auto& reason : r->reasons) body += "\n" + xml_escape(reason);
      if (r->outcome == Outcome::fail)
        x += "      <failure type=\"fail\" message=\"" + xml_escape(r->message) + "\">" + body + "</failure>\n";
      else if (r->outcome == Outcome::tolerated)
        x += "      <system-out>" + body + "</system-out>\n";
      else
        x += "      <error type=\"" + std::string(kOutcomes[static_cast<int>(r->outcome)]) + "\" message=\"" +
             xml_escape(r->message) + "\">" + body + "</error>\n";
      x += "    </testcase>\n";
    }
    x += "  </testsuite>\n";
  }
  return x + "</testsuites>\n";
}

// TAP version 13: "ok N - NAME", "not ok N - NAME # outcome: message" (tolerated: ok with a note).
std::string tap_text(const std::vector<CaseResult>& results) {
  std::string t = "TAP version 13\n1.." + std::to_string(results.size()) + "\n";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const CaseResult& r = results[k];
    const bool ok = r.outcome == Outcome::pass || r.outcome == Outcome::tolerated;
    std::string msg = r.message;
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    t += (ok ? "ok " : "not ok ") + std::to_string(k + 1) + " - " + r.c->name;
    if (r.outcome != Outcome::pass) t += std::string(" # ") + kOutcomes[static_cast<int>(r.outcome)] + ": " + msg;
    t += "\n";
    for (const auto& reason : r.reasons) t += "# " + reason + "\n";
  }
  return t;
}

// The scorecard as one self-contained HTML page: totals, per tag, every case that did not pass.
std::string html_page(const Suite& s, const std::string& target, const std::vector<CaseResult>& results,
                      const std::map<std::string, Counts>& tags, const Counts& all) {
  std::string h = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>exactgrasp suite " + s.version +
                  "</title><style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:"
                  "collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left;overflow-wrap:anywhere}"
                  ".fail,.crash,.timeout{background:#fdd}.tolerated{background:#ffd}</style></head><body>\n";
  h += "<h1>exactgrasp suite " + s.version + "</h1>\n<p>digest " + s.digest + "<br>target <code>" + xml_escape(target) +
       "</code></p>\n<p>";
  for (int k = 0; k < 5; ++k) h += std::string(kOutcomes[k]) + " " + std::to_string(all.by[k]) + (k < 4 ? ", " : "");
  h += " of " + std::to_string(all.total()) + "</p>\n<h2>By tag</h2>\n<table><tr><th>tag</th>";
  for (const char* o : kOutcomes) h += std::string("<th>") + o + "</th>";
  h += "</tr>\n";
  for (const auto& [tag, c] : tags) {
    h += "<tr><td>" + xml_escape(tag) + "</td>";
    for (int k = 0; k < 5; ++k) h += "<td>" + std::to_string(c.by[k]) + "</td>";
    h += "</tr>\n";
  }
  h += "</table>\n<h2>Cases that did not pass</h2>\n<table><tr><th>case</th><th>outcome</th><th>why</th></tr>\n";
  for (const auto& r : results) {
    if (r.outcome == Outcome::pass) continue;
    const char* o = kOutcomes[static_cast<int>(r.outcome)];
    std::string why = xml_escape(r.message);
    for (const auto& reason : r.reasons) why += "<br>" + xml_escape(reason);
    h += std::string("<tr class=\"") + o + "\"><td>" + xml_escape(r.c->name) + "</td><td>" + o + "</td><td>" + why +
         "</td></tr>\n";
  }
  return h + "</table>\n</body></html>\n";
}

// Now in UTC as ISO 8601 without a zone (JUnit's timestamp).
std::string utc_timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

// --jobs J: 1 .. 256 threads (default 1).
unsigned jobs_option(const Args& args) {
  const std::uint64_t j = parse_count(args, "--jobs", 1, 1);
  if (j > 256) throw UsageError("--jobs must be at most 256");
  return static_cast<unsigned>(j);
}

// `text` into `path`, atomically (exact/output_file.hpp).
void write_output(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

// suite run: the selected cases scored, the scorecard on stdout and in the files asked for.
int suite_run(Args& args) {
  const Suite s = load_suite(args);
  const auto selected = select_cases(s, args);
  const bool pairs = args.has("--pairs");
  const auto engine = args.value("--engine");
  const auto command = args.value("--against");
  if (engine.has_value() == command.has_value())
    throw UsageError("give the tool to score: --engine NAME (" + engine_names(nullptr, " or ") +
                     ") or --against 'CMD {contacts}'");
  const double timeout = args.value("--timeout") ? parse_seconds("--timeout", *args.value("--timeout")) : 10;
  const MarginTolerance band = tolerance_options(args);
  ReportFormat format;
  format.arity = pairs ? 2 : 3;
  format.header = args.has("--header");
  format.one_based = args.has("--one-based");
  if (auto c = args.value("--columns")) format.columns = parse_column_list(*c);
  if (engine && (format.header || !format.columns.empty()))
    throw UsageError("--header and --columns describe the output of --against CMD");
  std::string target;
  fuzz::Engines engines;
  if (engine) {
    const EngineEntry* e = find_engine(*engine);
    if (!e) throw UsageError("unknown engine '" + *engine + "' (" + engine_names(nullptr, " or ") + ")");
    double tol = e->default_tolerance;
    if (auto t = args.value("--tolerance")) {
      const Q q = parse_rational(*t, Where{"<command line>", 0, 0, "--tolerance"});
      if (sgn(q) < 0) throw UsageError("--tolerance must be >= 0");
      tol = q.get_d();
    }
    fuzz::EngineFn inner = fuzz::registry_engine(*e, tol);
    // The list the run is about only: triples, or pairs with --pairs. A tolerant engine refuses
    // what `enumerate --engine NAME` refuses (exit 2 there): components out of the double range.
    engines.add("cmd", [inner, pairs, exact = e->exact](fuzz::CaseContext& c) {
      if (!exact)
        if (const auto problem = fast::double_range_problem(c.set())) {
          fuzz::Answer refused;
          refused.status = fuzz::Answer::Status::failed;
          refused.message = "refused (as enumerate refuses it, exit 2): " + problem->message;
          return refused;
        }
      fuzz::Answer a = inner(c);
      if (pairs) a.triples.clear();
      else a.pairs.clear(), a.has_pairs = false;
      return a;
    }, false);
    target = "--engine " + *engine;
  } else {
    if (command->empty()) throw UsageError("--against needs a command, e.g. --against 'mytool {contacts}'");
    engines.add("cmd", fuzz::command_engine(*command, timeout, format), false);
    target = *command;
  }
  if (band.active())
    engines.set_tolerance([band](const ContactSet& set, std::span<const std::uint32_t> g) {
      return band.tolerates(grasp_margin(set, Grasp(g.begin(), g.end())));
    });
  engines.add("expected", [](fuzz::CaseContext&) -> fuzz::Answer { throw std::logic_error("the suite's lists"); }, true);
  const unsigned jobs = jobs_option(args);
  const unsigned base = format.one_based ? 1 : 0;

  // The cases on `jobs` threads, each with its own scratch directory; results kept in suite order.
  std::vector<CaseResult> results(selected.size());
  std::atomic<std::size_t> next{0};
  std::mutex error_mu;
  std::exception_ptr error;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    const std::string scratch = command ? fuzz::make_scratch_dir() : std::string();
    try {
      for (std::size_t k; (k = next++) < selected.size();)
        results[k] = score_case(s, *selected[k], engines, pairs, base, scratch);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mu);
      if (!error) error = std::current_exception();
      next = selected.size();
    }
    if (!scratch.empty()) fuzz::remove_tree(scratch);
  };
  std::vector<std::thread> threads;
  for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // The scorecard: per case, per tag, in total.
  Counts all;
  std::map<std::string, Counts> tags;
  for (const auto& r : results) {
    ++all.by[static_cast<int>(r.outcome)];
    for (const auto& t : r.c->tags) ++tags[t].by[static_cast<int>(r.outcome)];
  }
  std::string text;
  for (const auto& r : results) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%-9s ", kOutcomes[static_cast<int>(r.outcome)]);
    text += buf + r.c->name + " " + fixed(r.seconds) + " s";
    if (!r.message.empty()) text += ": " + r.message;
    text += "\n";
    for (const auto& reason : r.reasons) text += "  " + reason + "\n";
  }
  for (const auto& [tag, c] : tags) {
    if (c.total() == c.by[0] && !args.has("--all-tags")) continue;
    text += "tag " + tag;
    for (int k = 0; k < 5; ++k) text += std::string(" ") + kOutcomes[k] + " " + std::to_string(c.by[k]);
    text += "\n";
  }
  text += "suite " + s.version + " sha256 " + s.digest + ", " + (pairs ? "pairs" : "triples") + ", target " + target + "\n";
  text += "RESULT:";
  for (int k = 0; k < 5; ++k) text += std::string(" ") + kOutcomes[k] + " " + std::to_string(all.by[k]);
  text += " of " + std::to_string(all.total()) + " in " + fixed(wall, 2) + " s\n";
  std::cout << text;

  if (auto path = args.value("--json")) {
    nlohmann::json j;
    j["suite"] = s.version;
    j["digest"] = s.digest;
    j["target"] = valid_utf8(target);
    j["lists"] = pairs ? "pairs" : "triples";
    j["seconds"] = wall;
    for (int k = 0; k < 5; ++k) j["totals"][kOutcomes[k]] = all.by[k];
    j["cases"] = nlohmann::json::array();
    for (const auto& r : results) {
      nlohmann::json c;
      c["name"] = r.c->name;
      c["outcome"] = kOutcomes[static_cast<int>(r.outcome)];
      c["seconds"] = r.seconds;
      c["missing"] = r.missing;
      c["extra"] = r.extra;
      c["tolerated"] = r.tolerated;
      c["duplicates"] = r.duplicates;
      c["message"] = valid_utf8(r.message);
      c["reasons"] = r.reasons;
      c["tags"] = r.c->tags;
      j["cases"].push_back(std::move(c));
    }
    for (const auto& [tag, c] : tags)
      for (int k = 0; k < 5; ++k) j["tags"][tag][kOutcomes[k]] = c.by[k];
    write_output(*path, j.dump(1) + "\n");
  }
  if (auto path = args.value("--junit")) write_output(*path, junit_xml(s, target, results, utc_timestamp()));
  if (auto path = args.value("--tap")) write_output(*path, tap_text(results));
  if (auto path = args.value("--html")) write_output(*path, html_page(s, target, results, tags, all));
  return all.by[1] + all.by[3] + all.by[4] ? 1 : 0;
}

// ---- build, check, list, show, export ----------------------------------------------------------

// suite build DIR: the version's files from its recipes (all, or every --sample K-th).
int suite_build(Args& args) {
  args.expect_positionals(2, 2, "build DIR");
  const std::string dir = args.positionals()[1];
  const std::string source = args.value("--source").value_or(fs::path(EXACTGRASP_SOURCE_SUITE_DIR).parent_path().string());
  const std::uint64_t sample = parse_count(args, "--sample", 1, 1);
  const unsigned jobs = jobs_option(args);
  std::vector<Recipe> recipes = v1_recipes(source);
  std::vector<const Recipe*> todo;
  for (std::size_t k = 0; k < recipes.size(); k += sample) todo.push_back(&recipes[k]);
  std::vector<BuiltCase> built(todo.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex mu;
  auto worker = [&] {
    try {
      for (std::size_t k; (k = next++) < todo.size();) built[k] = build_case(*todo[k], decides_limit(kLatest));
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!error) error = std::current_exception();
      next = todo.size();
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  // Two recipes that made the same set are one case (the first one's name).
  std::set<std::string> hashes;
  std::vector<BuiltCase> unique;
  for (auto& b : built)
    if (hashes.insert(b.name.substr(b.name.rfind('-') + 1)).second) unique.push_back(std::move(b));
  const std::string digest = write_version(dir, kLatest, unique);
  std::size_t bytes = 0;
  for (const auto& b : unique)
    for (const auto& f : b.files) bytes += f.size();
  std::cout << "suite " << kLatest << ": " << unique.size() << " cases (" << recipes.size() << " recipes"
            << (sample > 1 ? ", every " + std::to_string(sample) + "-th built" : std::string()) << "), " << bytes
            << " bytes in " << dir << "\nsha256 " << digest << " (of SHA256SUMS; the pinned digest of " << kLatest
            << " is " << kPinned[0].digest << ")\n";
  return 0;
}

// The decides: tags of a case's manifest line, sorted.
std::vector<std::string> manifest_decides(const SuiteCase& c) {
  std::vector<std::string> out;
  for (const auto& t : c.tags)
    if (t.rfind("decides:", 0) == 0) out.push_back(t);
  std::sort(out.begin(), out.end());
  return out;
}

// The decides: tags on every FC triple of the set (the exact engine's list), sorted.
std::vector<std::string> complete_decides(const ContactSet& set, fuzz::CaseContext& ctx) {
  fuzz::Engines engines;
  return decides_tags(set, engines.run(engine_entry(EngineKind::exact).name, ctx).triples, kEveryTriple);
}

// Tags joined by commas ("-" for none).
std::string join(const std::vector<std::string>& tags) {
  std::string out;
  for (const auto& t : tags) out += (out.empty() ? "" : ",") + t;
  return out.empty() ? "-" : out;
}

// Every case against the exact engine and the brute force (both lists, byte for byte), and its
// decides: tags against those on every FC triple.
int suite_check(Args& args) {
  const Suite s = load_suite(args);
  const auto selected = select_cases(s, args);
  std::size_t bad = 0, more_decides = 0;
  for (const SuiteCase* c : selected) {
    const ContactSet set = read_contact_file(s.path(*c, ".txt"));
    const std::string triples = read_file(s.path(*c, ".triples")), pairs = read_file(s.path(*c, ".pairs"));
    fuzz::Engines engines;
    fuzz::CaseContext ctx(set);
    for (const EngineKind kind : {EngineKind::exact, EngineKind::brute}) {  // the registry's exact engines
      const char* e = engine_entry(kind).name;
      const fuzz::Answer& a = engines.run(e, ctx);
      const bool t_ok = fuzz::format_triples(a.triples) == triples, p_ok = fuzz::format_pairs(a.pairs) == pairs;
      if (!t_ok || !p_ok) {
        ++bad;
        std::cout << "differs " << c->name << ": engine " << e << (t_ok ? "" : " triples") << (p_ok ? "" : " pairs") << "\n";
      }
    }
    // The decides: tags on every FC triple: the manifest's must be among them; more is v1's limit.
    const std::vector<std::string> manifest = manifest_decides(*c), complete = complete_decides(set, ctx);
    if (!std::includes(complete.begin(), complete.end(), manifest.begin(), manifest.end())) {
      ++bad;
      std::cout << "differs " << c->name << ": decides: tags " << join(manifest) << " not among " << join(complete) << "\n";
    } else if (complete != manifest) {
      ++more_decides;
      std::cout << "decides " << c->name << ": " << join(complete) << " on every FC triple (manifest: " << join(manifest) << ")\n";
    }
  }
  std::cout << "suite " << s.version << " sha256 " << s.digest << ": " << selected.size() << " cases, "
            << (bad ? std::to_string(bad) + " differ" : std::string("every list equals the exact engine's and the brute force's"))
            << "\n";
  std::cout << "decides: tags on every FC triple: " << more_decides << " of " << selected.size() << " cases have more than "
            << (s.version == "v1" ? "v1's manifest, computed on the first " + std::to_string(kV1DecidesTriples) + " FC triples"
                                  : std::string("the manifest"))
            << "\n";
  return bad ? 1 : 0;
}

// suite list: the selected manifest lines; the digest and directory on stderr.
int suite_list(Args& args) {
  const Suite s = load_suite(args);
  for (const SuiteCase* c : select_cases(s, args)) std::cout << manifest_text(*c) << "\n";
  std::cerr << "suite " << s.version << " sha256 " << s.digest << " (" << s.dir << ")\n";
  return 0;
}

// suite show NAME: one case's line, files, contacts and lists.
int suite_show(Args& args) {
  args.expect_positionals(2, 2, "show NAME");
  const Suite s = load_suite(args);
  const std::string name = args.positionals()[1];
  for (const auto& c : s.cases) {
    if (c.name != name) continue;
    const ContactSet set = read_contact_file(s.path(c, ".txt"));
    fuzz::CaseContext ctx(set);
    std::cout << manifest_text(c) << "\nsuite " << s.version << " sha256 " << s.digest << "\n";
    std::cout << "decides on every FC triple: " << join(complete_decides(set, ctx)) << "\n";
    for (const char* ext : kCaseFiles) std::cout << "file " << s.path(c, ext) << "\n";
    std::cout << "contacts (x y lx ly rx ry)\n" << read_file(s.path(c, ".txt")) << "triples\n"
              << read_file(s.path(c, ".triples")) << "pairs\n" << read_file(s.path(c, ".pairs"));
    return 0;
  }
  throw UsageError("suite " + s.version + " has no case '" + name + "' (see 'exactgrasp suite list')");
}

// The cases as files for other tools: json (NAME.json, a contact file, and NAME.expected.json:
// name, tags, triples, pairs), text (the suite's own files)
// or csv (contacts, triples and pairs with header lines); and an index of names and tags.
int suite_export(Args& args) {
  args.expect_positionals(2, 2, "export DIR");
  const Suite s = load_suite(args);
  const auto selected = select_cases(s, args);
  const std::string dir = args.positionals()[1];
  const std::string format = args.value("--format").value_or("json");
  if (format != "json" && format != "text" && format != "csv")
    throw UsageError("--format expects json, text or csv, got '" + format + "'");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create directory '" + dir + "': " + ec.message());
  std::string index;
  for (const SuiteCase* c : selected) {
    const ContactSet set = read_contact_file(s.path(*c, ".txt"));
    const GraspList t = read_grasp_file(s.path(*c, ".triples"), 3, set.size());
    const GraspList p = read_grasp_file(s.path(*c, ".pairs"), 2, set.size());
    const std::string stem = dir + "/" + c->name;
    if (format == "json") {
      // NAME.json is a contact file (docs/formats.md: only "contacts"); the rest beside it.
      write_file_atomic(stem + ".json", fuzz::canonical_json(set));
      nlohmann::json j;
      j["name"] = c->name;
      j["suite"] = s.version;
      j["tags"] = c->tags;
      j["triples"] = nlohmann::json::array();
      for (const auto& g : t.grasps) j["triples"].push_back(g.indices);
      j["pairs"] = nlohmann::json::array();
      for (const auto& g : p.grasps) j["pairs"].push_back(g.indices);
      write_file_atomic(stem + ".expected.json", j.dump() + "\n");
    } else if (format == "text") {
      for (const char* ext : kCaseFiles) write_file_atomic(stem + ext, read_file(s.path(*c, ext)));
    } else {
      std::string contacts = "x,y,lx,ly,rx,ry\n", tr = "i,j,k\n", pr = "i,j\n";
      for (const auto& k : set.contacts)
        contacts += to_text(k.p.x) + "," + to_text(k.p.y) + "," + to_text(k.left.x) + "," + to_text(k.left.y) + "," +
                    to_text(k.right.x) + "," + to_text(k.right.y) + "\n";
      for (const auto& g : t.grasps)
        tr += std::to_string(g.indices[0]) + "," + std::to_string(g.indices[1]) + "," + std::to_string(g.indices[2]) + "\n";
      for (const auto& g : p.grasps) pr += std::to_string(g.indices[0]) + "," + std::to_string(g.indices[1]) + "\n";
      write_file_atomic(stem + ".contacts.csv", contacts);
      write_file_atomic(stem + ".triples.csv", tr);
      write_file_atomic(stem + ".pairs.csv", pr);
    }
    index += manifest_text(*c) + "\n";
  }
  write_file_atomic(dir + "/index.txt", "exactgrasp suite " + s.version + " sha256 " + s.digest + "\n" + index);
  std::cout << "exported " << selected.size() << " cases of suite " << s.version << " to " << dir << " (" << format << ")\n";
  return 0;
}

}  // namespace

// exactgrasp suite ACTION: the options of every action, then the action.
int cmd_suite(Args& args) {
  for (const char* f : {"--pairs", "--header", "--one-based", "--tolerate-zero", "--all-tags"}) args.flag(f);
  for (const char* o : {"--suite-dir", "--version", "--tags", "--case", "--engine", "--against", "--timeout",
                        "--tolerate-margin", "--columns", "--tolerance", "--jobs", "--json", "--junit", "--tap", "--html",
                        "--format", "--source", "--sample"})
    args.option(o);
  args.parse();
  if (args.positionals().empty()) throw UsageError("give an action: list, show, run, check, export or build");
  const std::string action = args.positionals()[0];
  if (action == "build") return suite_build(args);
  if (action == "list" || action == "run" || action == "check")
    args.expect_positionals(1, 1, action);
  if (action == "list") return suite_list(args);
  if (action == "show") return suite_show(args);
  if (action == "run") return suite_run(args);
  if (action == "check") return suite_check(args);
  if (action == "export") return suite_export(args);
  throw UsageError("unknown action '" + action + "' (list, show, run, check, export or build)");
}

}  // namespace exactgrasp::cli
