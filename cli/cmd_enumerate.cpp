// exactgrasp enumerate
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <span>
#include <thread>

#include "io.hpp"
#include "quality_options.hpp"
#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/exact/output_file.hpp"
#include "exactgrasp/fast/double_range.hpp"
#include "exactgrasp/fast/engines.hpp"
#include "exactgrasp/fast/shadow.hpp"
#include "exactgrasp/verify/grasp_writer.hpp"
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp::cli {
namespace {

void print_stats(const std::string& engine, const EngineStats* es, const FilterStats* fs, double seconds) {
  std::fprintf(stderr, "stats: engine %s, %.3f s\n", engine.c_str(), seconds);
  if (es) std::fputs(stats_text(*es).c_str(), stderr);  // engine/stats.hpp
  if (fs)
    std::fprintf(stderr, "stats: orientation signs past the static filter: per-determinant filter %llu, "
                         "zero by parallel forces %llu, exact GMP %llu\n",
                 static_cast<unsigned long long>(fs->semi_static), static_cast<unsigned long long>(fs->parallel_forces),
                 static_cast<unsigned long long>(fs->exact));
}

// The same as print_stats, as one JSON object written atomically to `path` (--stats-json FILE):
// {"engine", "seconds", "engine_stats" (engine/stats.hpp's stats_json, or null for the engines
// that keep none), "filter" (the exact orientation filter's counters, or null)}.
void write_stats_json(const std::string& path, const std::string& engine, const EngineStats* es,
                      const FilterStats* fs, double seconds) {
  std::string out = "{\"engine\":";
  exactgrasp::detail::json_string(out, engine.c_str());
  out += ",\"seconds\":";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", seconds);
  out += buf;
  out += ",\"engine_stats\":" + (es ? stats_json(*es) : std::string("null"));
  out += ",\"filter\":";
  if (fs)
    out += "{\"semi_static\":" + std::to_string(fs->semi_static) + ",\"parallel_forces\":" +
           std::to_string(fs->parallel_forces) + ",\"exact\":" + std::to_string(fs->exact) + "}";
  else
    out += "null";
  out += "}\n";
  write_file_atomic(path, out);
}

// A progress line on stderr (a terminal, or --progress): anchors done, triples so far, rate and
// an ETA from the engine's cost model; shown only once a run has taken EXACTGRASP_PROGRESS_AFTER
// seconds (default 2). On a terminal the line is redrawn in place, elsewhere a line every 5 s.
class ProgressMeter {
 public:
  ProgressMeter(std::uint32_t anchors, bool tty) : anchors_(anchors), tty_(tty) {
    if (const char* e = std::getenv("EXACTGRASP_PROGRESS_AFTER")) after_ = std::strtod(e, nullptr);
  }
  void update(std::uint32_t done, double cost_done, double cost_total, std::uint64_t triples) {
    const double t = std::chrono::duration<double>(Clock::now() - start_).count();
    if (t < after_ || t < last_ + (tty_ ? 0.5 : 5.0)) {
      if (done != anchors_ || !shown_) return;
    }
    last_ = t;
    const double rate = t > 0 ? static_cast<double>(triples) / t : 0;
    const double eta = cost_done > 0 ? t * (cost_total - cost_done) / cost_done : 0;
    std::fprintf(stderr, "%senumerate: anchors %u/%u (%.0f%% of the work), %llu triples, %.3g triples/s, ETA %.0f s%s",
                 tty_ ? "\r" : "", done, anchors_, cost_total > 0 ? 100 * cost_done / cost_total : 100.0,
                 static_cast<unsigned long long>(triples), rate, eta, tty_ ? "\x1b[K" : "\n");
    std::fflush(stderr);
    shown_ = true;
  }
  // Ends a redrawn line.
  ~ProgressMeter() {
    if (shown_ && tty_) std::fputc('\n', stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::uint32_t anchors_;
  bool tty_, shown_ = false;
  double after_ = 2, last_ = -1e9;
  Clock::time_point start_ = Clock::now();
};

// enumerate --margins: each canonical text line "i j k" (indices from `base`) followed by the
// grasp's exact margin and its decimal, "i j k MARGIN DECIMAL" (verify --columns 1,2,3 reads it).
void append_margins(const std::string& list, const ContactSet& set, std::uint32_t base, std::ostream& out) {
  std::string buf;
  std::istringstream lines(list);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    Grasp g;
    for (std::uint64_t x; fields >> x;) g.push_back(static_cast<std::uint32_t>(x - base));
    const Q m = grasp_margin(set, g);
    buf += line + " " + m.get_str() + " " + to_decimal(m) + "\n";
    if (buf.size() > (1u << 16)) out << buf, buf.clear();
  }
  out << buf;
}

// enumerate --quality/--top/--min-quality: the grasps of the canonical list with their exact eps
// (docs/quality.md), "i j k LOWER UPPER": those with eps >= min, then (top) the best K by exact eps,
// ties in the list's (lexicographic) order; without top in the list's order.
void append_quality(const std::string& list, const ContactSet& set, std::uint32_t base, const QualityParams& params,
                    const std::optional<Q>& min, const std::optional<std::uint64_t>& top, std::ostream& out) {
  std::vector<std::string> text;
  std::vector<Grasp> grasps;
  std::istringstream lines(list);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    Grasp g;
    for (std::uint64_t x; fields >> x;) g.push_back(static_cast<std::uint32_t>(x - base));
    text.push_back(line);
    grasps.push_back(std::move(g));
  }
  std::vector<Quality> values;
  const std::vector<std::size_t> kept = rank_by_quality(set, grasps, params, min, top, &values);
  std::string buf;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    buf += text[kept[k]] + " " + fixed_decimal(values[k].lower, params.digits) + " " +
           fixed_decimal(values[k].upper, params.digits) + "\n";
    if (buf.size() > (1u << 16)) out << buf, buf.clear();
  }
  out << buf;
}

// enumerate's output options: format, indexing, threads, shard, progress.
struct EnumerateOutput {
  GraspFormat format = GraspFormat::kText;
  std::uint32_t base = 0;
  unsigned threads = 1;
  AnchorRange anchors;
  bool header = true;     // bin: only the first shard's output has the header (shards concatenate)
  bool seekable = false;  // the output is a regular file (npy's count is patched in place)
  std::shared_ptr<ProgressMeter> meter;
  std::function<void(std::uint32_t, double, double, std::uint64_t)> progress;
};

// --threads N (default: every core).
unsigned output_threads(const Args& args) {
  if (auto t = args.value("--threads")) return parse_count(*t, "--threads", 1, 1024);
  return std::max(1u, std::thread::hardware_concurrency());
}

EnumerateOutput output_options(const Args& args, std::size_t contacts) {
  EnumerateOutput o;
  const auto n = static_cast<std::uint32_t>(contacts);
  if (auto f = args.value("--format"))
    if (!parse_grasp_format(*f, o.format) || o.format == GraspFormat::kCount)
      throw UsageError("--format: expected text, bin or npy, got '" + *f + "'");
  if (args.has("--count")) {
    if (args.value("--format")) throw UsageError("--count prints a number: it takes no --format");
    o.format = GraspFormat::kCount;
  }
  if (args.has("--one-based")) o.base = 1;
  o.threads = output_threads(args);
  o.anchors = AnchorRange{0, n};
  if (const auto sh = shard_option(args)) {
    o.anchors = shard_anchors(n, sh->first, sh->second);
    o.header = sh->first == 0 || o.format == GraspFormat::kNpy;
  }
  struct stat st {};
  if (auto path = args.value("-o")) o.seekable = ::stat(path->c_str(), &st) != 0 || S_ISREG(st.st_mode);
  else o.seekable = ::fstat(1, &st) == 0 && S_ISREG(st.st_mode);
  const bool tty = ::isatty(2) != 0;
  if ((tty || args.has("--progress")) && !args.has("--no-progress")) {
    o.meter = std::make_shared<ProgressMeter>(o.anchors.end - o.anchors.begin, tty);
    o.progress = [m = o.meter](std::uint32_t d, double c, double ct, std::uint64_t k) { m->update(d, c, ct, k); };
  }
  return o;
}

// The output-sensitive engines keep n × n bitmaps, per engine: the FC pairs (n²/8 bytes), the
// candidates (3n²/8) and, once a (b) row is proposed, Case (b)'s certain pairs by condition
// (6n²/8): 5n²/4 bytes at most. One thread is one engine; T > 1 threads are T engines and the
// first one's FC pairs. What could not fit in --max-memory (default: the machine's physical
// memory) is refused by the reader at the first contact too many (file and line, exit 2), naming
// the numbers — not after the whole file is parsed, and not hours later.
struct MemoryBound {
  std::uint64_t limit = 0;  // bytes; 0: unknown (no bound)
  long double per_n2 = 0;   // bytes per n²
  std::size_t max_contacts() const {
    if (limit == 0) return kMaxContacts;
    const auto n = static_cast<std::size_t>(std::sqrt(static_cast<long double>(limit) / per_n2));
    std::size_t m = n;  // the largest m with per_n2·m² <= limit (sqrt's rounding mended)
    while (m > 0 && per_n2 * static_cast<long double>(m) * static_cast<long double>(m) > static_cast<long double>(limit)) --m;
    while (per_n2 * static_cast<long double>(m + 1) * static_cast<long double>(m + 1) <= static_cast<long double>(limit) &&
           m < kMaxContacts)
      ++m;
    return std::min(m, kMaxContacts);
  }
};

MemoryBound memory_bound(const Args& args, unsigned threads, bool pairs) {
  MemoryBound b;
  b.limit = memory_limit(args).bytes;
  b.per_n2 = pairs ? 0.125L : threads == 1 ? 1.25L : 0.125L + static_cast<long double>(threads) * 1.25L;
  return b;
}

std::string memory_reason(const Args& args, const MemoryBound& b, bool pairs) {
  char msg[400];
  const auto m = static_cast<long double>(b.max_contacts() + 1);
  std::snprintf(msg, sizeof msg,
                "%zu contacts would need about %.0Lf bytes for the engine's bitmaps (n^2/8 for the FC pairs%s), "
                "more than the %s of %llu bytes; use fewer --threads, --engine brute (no bitmaps, O(n^3) time), "
                "or raise --max-memory",
                b.max_contacts() + 1, b.per_n2 * m * m, pairs ? "" : ", 5n^2/4 per thread",
                memory_limit(args).named(), static_cast<unsigned long long>(b.limit));
  return msg;
}

// --c-sweep scan|tree|adaptive (engine exact; default adaptive): how (c) finds the wrenches of
// its arcs (docs/engine.md step 5). The fast engine always scans (its signs have a tolerance).
CSweepMode c_sweep_option(const Args& args, const std::string& engine) {
  const auto m = args.value("--c-sweep");
  if (!m) return CSweepMode::adaptive;
  if (engine != engine_entry(EngineKind::exact).name)
    throw UsageError(std::string("--c-sweep applies to the engine ") + engine_entry(EngineKind::exact).name +
                     " (the tolerant engines always scan)");
  if (*m == "adaptive") return CSweepMode::adaptive;
  if (*m == "scan") return CSweepMode::scan;
  if (*m == "tree") return CSweepMode::tree;
  throw UsageError("unknown --c-sweep '" + *m + "' (expected scan, tree or adaptive)");
}

}  // namespace

int cmd_enumerate(Args& args) {
  args.flag("--pairs");
  args.flag("--stats");
  args.option("--stats-json");
  args.flag("--shadow");
  args.flag("--json");
  args.option("--engine");
  args.option("--tolerance");
  args.option("--case-b");
  args.option("--c-sweep");
  args.option("-o");
  args.flag("--as-double");
  args.flag("--count");
  args.flag("--one-based");
  args.flag("--progress");
  args.flag("--no-progress");
  args.option("--format");
  args.option("--threads");
  args.option("--shard");
  args.option("--max-memory");
  args.flag("--margins");
  declare_quality_options(args, "--quality");
  args.option("--top");
  args.option("--min-quality");
  declare_spatial_options(args);
  args.parse();
  args.expect_positionals(1, 1, "CONTACTS");
  if (spatial_input(args, args.positionals()[0])) return spatial_enumerate(args);
  const std::string engine = args.value("--engine").value_or(engines()[0].name);
  const EngineEntry* entry = find_engine(engine);
  if (!entry) throw UsageError("unknown engine '" + engine + "' (expected " + engine_names(nullptr, " or ") + ")");
  // fast: the careful default; double-brute: the naive peer, plain signs.
  double tol = entry->default_tolerance;
  if (auto t = args.value("--tolerance")) {
    if (entry->exact)
      throw UsageError("--tolerance applies to the floating-point engines only (" +
                       engine_names(is_tolerant_engine, ", ") + ")");
    const Q q = parse_rational(*t, Where{"<command line>", 0, 0, "--tolerance"});
    if (sgn(q) < 0) throw UsageError("--tolerance must be >= 0");
    tol = q.get_d();
  }
  CaseBMode case_b = CaseBMode::rows;
  if (auto m = args.value("--case-b")) {
    if (*m == "wholesale") case_b = CaseBMode::wholesale;
    else if (*m != "rows") throw UsageError("unknown --case-b '" + *m + "' (expected rows or wholesale)");
    if (!entry->threads)
      throw UsageError("--case-b applies to the engines " +
                       engine_names([](const EngineEntry& e) { return e.threads; }, " and "));
  }
  const CSweepMode c_sweep = c_sweep_option(args, engine);
  const bool pairs = args.has("--pairs");
  ReadOptions read_options{args.has("--as-double")};
  if (entry->threads) {
    const MemoryBound bound = memory_bound(args, output_threads(args), pairs);
    if (bound.max_contacts() < kMaxContacts) {
      read_options.max_contacts = bound.max_contacts();
      read_options.max_contacts_reason = memory_reason(args, bound, pairs);
    }
  }
  const ContactSet set = read_contact_file(args.positionals()[0], read_options);
  if (!entry->exact) fast::require_double_range(set);  // before any output: never a garbage answer with exit 0
  if (args.has("--json") && !args.has("--shadow")) throw UsageError("--json goes with --shadow");
  if (args.has("--shadow")) {
    if (!entry->shadow)
      throw UsageError("--shadow runs with --engine " +
                       engine_names([](const EngineEntry& e) { return e.shadow; }, " or "));
    const fast::ShadowReport r = fast::run_shadow(set, tol, pairs, case_b);
    if (auto path = args.value("-o")) {  // the fast engine's grasp list, as without --shadow
      AtomicFile f(*path);
      GraspOut out(f.stream());
      for (const auto& g : r.fast_grasps) {
        if (g.size() == 2) out.put({g[0], g[1]});
        else out.put({g[0], g[1], g[2]});
      }
      out.flush();
      f.commit();
    }
    if (args.has("--json")) std::cout << fast::shadow_json(r).dump(2) << "\n";
    else std::cout << fast::shadow_text(r);
    return r.disagreements ? 1 : 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const EnumerateOutput o = output_options(args, set.size());
  EngineStats es;
  FilterStats fs;
  const EngineStats* esp = nullptr;
  EngineInput input(set, tol);  // the exact engines' table, built once
  if (entry->exact) input.table();
  const auto n = static_cast<std::uint32_t>(set.size());
  const bool margins = args.has("--margins");
  if (margins && o.format != GraspFormat::kText)
    throw UsageError("--margins writes text lines: it takes no --count or --format");
  // --quality METRIC (and its parameters), --min-quality Q, --top K (docs/formats.md "enumerate --quality")
  const bool quality = has_quality_options(args, "--quality") || args.value("--top") || args.value("--min-quality");
  std::optional<Q> min_quality;
  std::optional<std::uint64_t> top;
  QualityParams qparams;
  if (quality) {
    if (o.format != GraspFormat::kText || margins)
      throw UsageError("--quality, --top and --min-quality write text lines: they take no --count, --format or --margins");
    if (o.anchors.begin != 0 || o.anchors.end != n)
      throw UsageError("--quality, --top and --min-quality rank the whole set: they take no --shard");
    qparams = quality_options(args, "--quality");
    if (auto m = args.value("--min-quality")) {
      min_quality = parse_rational(*m, Where{"<command line>", 0, 0, "--min-quality"});
      if (sgn(*min_quality) < 0) throw UsageError("--min-quality needs Q >= 0, got '" + *m + "'");
    }
    if (auto t = args.value("--top")) {
      if (t->empty() || t->size() > 18 || t->find_first_not_of("0123456789") != std::string::npos || std::stoull(*t) == 0)
        throw UsageError("--top needs a positive integer K, got '" + *t + "'");
      top = std::stoull(*t);
    }
  }
  const auto body = [&](std::ostream& os) {
    auto write = [&](std::string_view b) {  // stops the run at the first failed write
      os.write(b.data(), static_cast<std::streamsize>(b.size()));
      check_stream(os);
    };
    if (pairs) {
      std::vector<std::array<std::uint32_t, 2>> all;
      if (entry->threads) esp = &es;
      all = entry->fc_pairs(input, esp ? &es : nullptr);
      // A shard's pairs: those whose first index is in the shard's anchors.
      auto lo = std::lower_bound(all.begin(), all.end(), std::array<std::uint32_t, 2>{o.anchors.begin, 0});
      auto hi = std::lower_bound(all.begin(), all.end(), std::array<std::uint32_t, 2>{o.anchors.end, 0});
      const std::span<const std::array<std::uint32_t, 2>> mine(all.data() + (lo - all.begin()), static_cast<std::size_t>(hi - lo));
      if (o.format == GraspFormat::kCount) {
        os << mine.size() << "\n";
        return;
      }
      if (o.header) write(grasp_header(o.format, 2, n, mine.size()));
      write(encode_grasps(o.format, mine, o.base));
      return;
    }
    auto run = [&](BufferedSink& sink, const std::function<void(std::string_view)>& out, bool progress) {
      EnumerationOptions eo;
      eo.anchors = o.anchors;
      eo.case_b = case_b;
      eo.c_sweep = c_sweep;
      if (progress) eo.progress = o.progress;
      if (entry->threads) return esp = &es, entry->enumerate(input, o.threads, sink, out, eo, &es, &fs);
      // The other engines: one thread, every triple, the shard's anchors kept.
      auto keep = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
        if (i < o.anchors.begin || i >= o.anchors.end) return;
        sink.triple(i, j, k);
        if (sink.bytes.size() >= (std::size_t{1} << 20)) out(sink.bytes), sink.bytes.clear();
      };
      entry->triples(input, keep, nullptr);
      if (!sink.bytes.empty()) out(sink.bytes), sink.bytes.clear();
      return sink.triples;
    };
    auto sink = make_triple_sink(o.format, n, o.base);
    if (o.format == GraspFormat::kCount) {
      os << run(*sink, write, true) << "\n";
      return;
    }
    if (o.format == GraspFormat::kNpy) {
      // The header names the count: patched in place where the output can seek, else counted
      // by a first pass (docs/formats.md).
      if (o.seekable) {
        const std::streampos at = os.tellp();
        write(grasp_header(o.format, 3, n, 0));
        const std::uint64_t k = run(*sink, write, true);
        os.seekp(at);
        write(grasp_header(o.format, 3, n, k));
        os.seekp(0, std::ios::end);
      } else {
        auto counter = make_triple_sink(GraspFormat::kCount, n, 0);
        const std::uint64_t k = run(*counter, write, false);
        write(grasp_header(o.format, 3, n, k));
        run(*sink, write, true);
      }
      return;
    }
    if (o.header) write(grasp_header(o.format, 3, n, 0));
    run(*sink, write, true);
  };
  with_output(args, [&](std::ostream& out) {
    if (quality) {
      std::ostringstream list;  // the grasp list, then the grasps kept with their eps
      body(list);
      return append_quality(list.str(), set, o.base, qparams, min_quality, top, out);
    }
    if (!margins) return body(out);
    std::ostringstream list;  // the grasp list, then each line with its margin
    body(list);
    append_margins(list.str(), set, o.base, out);
  });
  // The exact filter's counters: the driver's sum over its threads, or the one table's.
  const FilterStats* filter = entry->exact ? (entry->threads ? &fs : &input.table().stats) : nullptr;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (args.has("--stats")) print_stats(engine, esp, filter, seconds);
  if (const auto path = args.value("--stats-json")) write_stats_json(*path, engine, esp, filter, seconds);
  return 0;
}

}  // namespace exactgrasp::cli
