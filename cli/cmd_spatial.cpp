// The commands on spatial contact sets (docs/formats.md "Spatial contacts and grasps"):
// enumerate, verify, certify and check dispatch here when CONTACTS is spatial.
#include <algorithm>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "cli.hpp"
#include "io.hpp"
#include "check_core.h"
#include "spatial_core.h"
#include "exactgrasp/exact/json_exact.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/spatial/certificate.hpp"
#include "exactgrasp/spatial/enumerate.hpp"
#include "exactgrasp/spatial/reader.hpp"
#include "exactgrasp/verify/checker.hpp"
#include "exactgrasp/verify/report_reader.hpp"

namespace exactgrasp::cli {

namespace {

using spatial::Decision;

// Refuses every given option not in `allowed`: it has no meaning for a spatial set (yet).
void only(const Args& args, std::initializer_list<const char*> allowed) {
  for (const auto& g : args.given())
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return g == a; }))
      throw UsageError(g + " is not available for spatial contact sets (docs/formats.md \"Spatial contacts and grasps\")");
}

// --fingers K (2 to 8; --pairs is 2), default 3.
std::size_t fingers(const Args& args) {
  const auto f = args.value("--fingers");
  if (f && args.has("--pairs")) throw UsageError("--pairs and --fingers exclude each other");
  if (args.has("--pairs")) return 2;
  if (args.has("--triples")) return 3;
  return f ? parse_count(*f, "--fingers", 2, 8) : 3;
}

spatial::SpatialSet read_set(const Args& args, const std::string& path) {
  spatial::SpatialReadOptions o;
  o.base.as_double = args.has("--as-double");
  if (auto m = args.value("--edges-count"))
    o.edges_count = static_cast<int>(parse_count(*m, "--edges-count", spatial::kMinEdges, spatial::kMaxEdges));
  return spatial::read_spatial_contact_file(path, o);
}

unsigned threads(const Args& args) {
  const auto t = args.value("--threads");
  if (!t) return 1;
  if (*t == "auto") return std::max(1u, std::thread::hardware_concurrency());
  return parse_count(*t, "--threads", 1, 1024);
}

std::string grasp_text(std::span<const std::uint32_t> g, unsigned base) {
  std::string s;
  for (std::size_t k = 0; k < g.size(); ++k) s += (k ? " " : "") + std::to_string(g[k] + base);
  return s;
}

std::string noun(std::size_t k) {
  if (k == 2) return "pairs";
  if (k == 3) return "triples";
  if (k == 4) return "quadruples";
  return "grasps of " + std::to_string(k);
}

// The ids of a spatial set as a planar ContactSet (the grasp-list reader names contacts by them).
ContactSet id_set(const spatial::SpatialSet& set) {
  ContactSet s;
  s.source = set.source;
  s.contacts.resize(set.size());
  for (std::size_t k = 0; k < set.size(); ++k) {
    s.contacts[k].id = set.contacts[k].id;
    s.contacts[k].where = set.contacts[k].where;
  }
  return s;
}

}  // namespace

void declare_spatial_options(Args& args) {
  args.option("--fingers");
  args.option("--edges-count");
}

bool spatial_input(const Args& args, const std::string& path) {
  if (spatial::contact_file_dimension(path) == 3) return true;
  for (const char* o : {"--fingers", "--edges-count"})
    if (args.value(o))
      throw UsageError(std::string(o) + " is for spatial contact sets; '" + path + "' is planar" +
                       (std::string(o) == "--fingers" ? " (use --pairs for pairs)" : ""));
  return false;
}

int spatial_enumerate(Args& args) {
  only(args, {"--pairs", "--fingers", "--edges-count", "--count", "-o", "--threads", "--one-based", "--as-double",
              "--progress", "--no-progress"});
  const std::size_t k = fingers(args);
  const auto set = read_set(args, args.positionals()[0]);
  const auto prepared = spatial::prepare(set);
  const unsigned base = args.has("--one-based") ? 1 : 0;
  with_output(args, [&](std::ostream& os) {
    std::uint64_t count = 0;
    std::string buf;
    spatial::for_each_grasp(
        prepared, k,
        [&](std::span<const std::uint32_t> g, const Decision<6>& d) {
          if (!d.fc) return;
          ++count;
          if (args.has("--count")) return;
          buf += grasp_text(g, base) + "\n";
          if (buf.size() > (1u << 16)) {
            os << buf;
            buf.clear();
            check_stream(os);
          }
        },
        threads(args));
    if (args.has("--count")) os << count << "\n";
    os << buf;
  });
  return 0;
}

int spatial_verify(Args& args) {
  only(args, {"--pairs", "--fingers", "--edges-count", "--header", "--columns", "--one-based", "--ids", "--as-double"});
  const std::size_t k = fingers(args);
  const auto set = read_set(args, args.positionals()[0]);
  const ContactSet ids = id_set(set);
  ReportFormat f;
  f.arity = k;
  f.header = args.has("--header");
  f.one_based = args.has("--one-based");
  f.ids = args.has("--ids");
  if (f.ids && f.one_based) throw UsageError("--ids and --one-based exclude each other");
  if (auto c = args.value("--columns")) f.columns = parse_column_list(*c);
  // The listed grasps (first line of each) and the repeats.
  std::map<std::vector<std::uint32_t>, std::size_t> listed;
  std::vector<std::pair<std::vector<std::uint32_t>, std::pair<std::size_t, std::size_t>>> repeats;
  ReportReader reader(args.positionals()[1], ids, f);
  while (reader.next()) {
    std::vector<std::uint32_t> g(reader.indices(), reader.indices() + k);
    const auto [it, fresh] = listed.emplace(g, reader.line());
    if (!fresh) repeats.push_back({g, {it->second, reader.line()}});
  }
  const auto prepared = spatial::prepare(set);
  const unsigned base = f.one_based ? 1 : 0;
  std::string details;
  std::uint64_t missing = 0, extra = 0, agree = 0;
  spatial::for_each_grasp(prepared, k, [&](std::span<const std::uint32_t> g, const Decision<6>& d) {
    const bool is_listed = listed.count(std::vector<std::uint32_t>(g.begin(), g.end())) > 0;
    if (d.fc == is_listed) {
      agree += d.fc;
      return;
    }
    if (d.fc) {
      ++missing;
      details += "missing " + grasp_text(g, base) + "\n  FC: lambda > 0 (every wrench) with sum lambda w = 0, and 6 independent wrenches\n";
    } else {
      ++extra;
      std::string v;
      for (const auto& x : d.normal) v += (v.empty() ? "" : ", ") + x.get_str();
      details += "extra " + grasp_text(g, base) + "\n  not FC: v = (" + v + ") has v.w >= 0 for every wrench of the grasp\n";
    }
  });
  std::cout << "missing " << missing << " extra " << extra << " agree " << agree << "\n" << details;
  for (const auto& [g, lines] : repeats)
    std::cout << "duplicate " << grasp_text(g, base) << ": lines " << lines.first << ", " << lines.second << "\n";
  return missing == 0 && extra == 0 ? 0 : 1;
}

int spatial_certify(Args& args) {
  only(args, {"--pairs", "--fingers", "--edges-count", "--complete", "--canonical", "--contacts-out", "-o", "--as-double"});
  const std::size_t k = fingers(args);
  const auto set = read_set(args, args.positionals()[0]);
  const auto prepared = spatial::prepare(set);
  const bool canonical = args.has("--canonical");
  std::vector<std::vector<std::uint32_t>> grasps;
  if (args.positionals().size() == 2) {
    if (args.has("--complete")) throw UsageError("--complete proves every grasp: not with GRASPS");
    for (auto& g : load_grasps(args.positionals()[1], k, set.size())) {
      std::sort(g.grasp.begin(), g.grasp.end());
      grasps.push_back(g.grasp);
    }
  }
  if (auto out = args.value("--contacts-out")) {
    AtomicFile f(*out);
    f.stream() << spatial::canonical_contacts(set);
    f.commit();
  }
  with_output(args, [&](std::ostream& os) {
    if (canonical) os << spatial::canonical_header(k, set.size()) << "\n";
    const auto put = [&](std::span<const std::uint32_t> g, const Decision<6>& d) {
      os << (canonical ? spatial::canonical_line(g, d) : spatial::json_line(g, d)) << "\n";
    };
    if (args.positionals().size() == 2)
      for (const auto& g : grasps) put(g, spatial::decide_grasp(prepared, g));
    else
      spatial::for_each_grasp(prepared, k, put);
  });
  return 0;
}

int spatial_check(Args& args) {
  if (args.has("--complete"))
    throw UsageError("--complete on a spatial set: check the canonical complete proof with exactgrasp-check --complete "
                     "(certify --complete --canonical --contacts-out SET writes it)");
  only(args, {"--pairs", "--triples", "--fingers", "--edges-count", "--as-double"});
  const std::size_t k = fingers(args);
  if (args.positionals().size() != 2) throw UsageError("a spatial check takes CONTACTS CERTIFICATES");
  const auto set = read_set(args, args.positionals()[0]);
  const std::string path = args.positionals()[1];
  // The standalone checker's core (proofcheck/spatial_core.c) on the canonical contacts.
  egs* core = egs_new(set.size(), static_cast<unsigned>(k));
  if (!core) throw std::bad_alloc();
  struct Free {
    egs* c;
    ~Free() { egs_free(c); }
  } guard{core};
  for (std::size_t i = 0; i < set.size(); ++i) {
    const auto& c = set.contacts[i];
    std::vector<Q> q{c.p[0], c.p[1], c.p[2], c.normal[0], c.normal[1], c.normal[2], c.gamma};
    std::vector<Q> e;
    for (const auto& x : c.edges) e.insert(e.end(), x.begin(), x.end());
    if (const char* why = egs_contact(core, i, q[0].get_mpq_t(), c.edges.size(), e[0].get_mpq_t()))
      throw InputError(c.where, why);
  }
  const std::string text = read_file(path);
  std::uint64_t lines = 0, fails = 0;
  std::size_t line_no = 0, pos = 0;
  std::map<std::vector<std::uint32_t>, std::size_t> seen;
  std::string report;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const Where at{path, line_no, 1, ""};
    const nlohmann::json j = parse_json_exact(line, at);
    const auto need = [&](const char* key) -> const nlohmann::json& {
      if (!j.is_object() || !j.contains(key)) throw InputError(Where{path, line_no, 1, key}, "missing");
      return j.at(key);
    };
    const auto& jg = need("grasp");
    if (!jg.is_array() || jg.size() != k)
      throw InputError(Where{path, line_no, 1, "grasp"}, "expected " + std::to_string(k) + " contact indices (" + noun(k) + " are claimed)");
    std::vector<unsigned long> g;
    for (const auto& x : jg) {
      if (!x.is_number_integer() || x.get<std::int64_t>() < 0 || x.get<std::uint64_t>() >= set.size())
        throw InputError(Where{path, line_no, 1, "grasp"}, "expected contact indices from 0 to " + std::to_string(set.size() - 1));
      g.push_back(x.get<unsigned long>());
    }
    const auto& jfc = need("fc");
    if (!jfc.is_boolean()) throw InputError(Where{path, line_no, 1, "fc"}, "expected true or false");
    const auto numbers = [&](const char* key, std::size_t count) {
      const auto& a = need(key);
      if (!a.is_array() || (count && a.size() != count))
        throw InputError(Where{path, line_no, 1, key}, count ? "expected an array of " + std::to_string(count) + " integers" : "expected an array of integers");
      std::vector<mpz_class> z;
      for (std::size_t i = 0; i < a.size(); ++i) {
        const Q q = json_rational(a[i], Where{path, line_no, 1, std::string(key) + "[" + std::to_string(i) + "]"});
        if (q.get_den() != 1) throw InputError(Where{path, line_no, 1, std::string(key) + "[" + std::to_string(i) + "]"}, "expected an integer");
        z.push_back(q.get_num());
      }
      return z;
    };
    ++lines;
    const char* why = nullptr;
    if (jfc.get<bool>()) {
      const auto b = numbers("basis", 6);
      unsigned long basis[6];
      for (int i = 0; i < 6; ++i) basis[i] = b[static_cast<std::size_t>(i)].fits_ulong_p() ? b[static_cast<std::size_t>(i)].get_ui() : ULONG_MAX;
      const auto lambda = numbers("lambda", 0);
      if (lambda.size() != egs_grasp_wrenches(core, g.data())) why = "one lambda per wrench of the grasp is needed";
      else {
        std::vector<__mpz_struct> raw(lambda.size());  // consecutive, as the C core reads them
        for (std::size_t i = 0; i < lambda.size(); ++i) mpz_init_set(&raw[i], lambda[i].get_mpz_t());
        why = egs_fc(core, g.data(), basis, raw.data(), 0);
        for (auto& r : raw) mpz_clear(&r);
      }
    } else {
      const auto v = numbers("normal", 6);
      mpz_t raw[6];
      for (int i = 0; i < 6; ++i) mpz_init_set(raw[i], v[static_cast<std::size_t>(i)].get_mpz_t());
      why = egs_not_fc(core, raw[0], g.data());
      for (auto& r : raw) mpz_clear(r);
    }
    std::vector<std::uint32_t> key(g.begin(), g.end());
    std::sort(key.begin(), key.end());
    if (why) {
      ++fails;
      report += "fails " + grasp_text(key, 0) + ": " + why + "\n";
    }
    const auto [it, fresh] = seen.emplace(key, line_no);
    if (!fresh) report += "repeated " + grasp_text(key, 0) + ": lines " + std::to_string(it->second) + ", " + std::to_string(line_no) + "\n";
  }
  std::cout << "certificates " << lines << " hold " << lines - fails << " fail " << fails << "\n" << report;
  if (lines == 0) std::cout << "no certificates: nothing is proved\n";
  std::cout << "about " << noun(k) << " of " << set.size() << " spatial contacts, sha256 "
            << sha256_hex(spatial::canonical_contacts(set)) << "\n";
  return lines > 0 && fails == 0 ? 0 : 1;
}

}  // namespace exactgrasp::cli
