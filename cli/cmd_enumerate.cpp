// exactgrasp enumerate
#include <chrono>
#include <cstdio>

#include "io.hpp"
#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fast/double_brute.hpp"
#include "exactgrasp/fast/fast_engine.hpp"
#include "exactgrasp/fast/shadow.hpp"
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp::cli {
namespace {

void print_stats(const std::string& engine, const EngineStats* es, const FilterStats* fs, double seconds) {
  std::fprintf(stderr, "stats: engine %s, %.3f s\n", engine.c_str(), seconds);
  if (es) {
    std::fprintf(stderr, "stats: FC triples %llu, FC pairs %llu, candidate triples %llu (tested exactly %llu, "
                         "rejected %llu), anchors without frame %llu\n",
                 static_cast<unsigned long long>(es->triples), static_cast<unsigned long long>(es->pairs),
                 static_cast<unsigned long long>(es->candidates), static_cast<unsigned long long>(es->tested),
                 static_cast<unsigned long long>(es->rejected),
                 static_cast<unsigned long long>(es->anchors_without_frame));
    std::fprintf(stderr, "stats: %-46s %12s %12s %12s\n", "case", "proposed", "found", "only it");
    for (unsigned s = 0; s < EngineStats::kSources; ++s)
      std::fprintf(stderr, "stats: %-46s %12llu %12llu %12llu\n", EngineStats::kSourceNames[s],
                   static_cast<unsigned long long>(es->proposed[s]), static_cast<unsigned long long>(es->found[s]),
                   static_cast<unsigned long long>(es->only[s]));
    std::fprintf(stderr, "stats: time: pairs %.3f s, triples %.3f s; (c) sweep looked at %llu wrenches\n",
                 es->seconds_pairs, es->seconds_triples, static_cast<unsigned long long>(es->wedge_scanned));
    std::fprintf(stderr, "stats: triples by phase: (b) and angular order %.3f s, (a) crossings %.3f s, "
                         "(c) sweeps %.3f s, rows (exact tests, output) %.3f s\n",
                 es->seconds_order, es->seconds_crossings, es->seconds_cones, es->seconds_rows);
  }
  if (fs)
    std::fprintf(stderr, "stats: orientation signs past the static filter: per-determinant filter %llu, "
                         "zero by parallel forces %llu, exact GMP %llu\n",
                 static_cast<unsigned long long>(fs->semi_static), static_cast<unsigned long long>(fs->parallel_forces),
                 static_cast<unsigned long long>(fs->exact));
}

}  // namespace

int cmd_enumerate(Args& args) {
  args.flag("--pairs");
  args.flag("--stats");
  args.flag("--shadow");
  args.flag("--json");
  args.option("--engine");
  args.option("--tolerance");
  args.option("-o");
  args.flag("--as-double");
  args.flag("--margins");
  args.parse();
  args.expect_positionals(1, 1, "CONTACTS");
  const std::string engine = args.value("--engine").value_or("exact");
  if (engine != "exact" && engine != "brute" && engine != "fast" && engine != "double-brute")
    throw UsageError("unknown engine '" + engine + "' (expected exact, fast, brute or double-brute)");
  // fast: the careful default; double-brute: the naive peer, plain signs.
  double tol = engine == "fast" ? fast::kDefaultTolerance : 0.0;
  if (auto t = args.value("--tolerance")) {
    if (engine != "fast" && engine != "double-brute")
      throw UsageError("--tolerance applies to the floating-point engines only (fast, double-brute)");
    const Q q = parse_rational(*t, Where{"<command line>", 0, 0, "--tolerance"});
    if (sgn(q) < 0) throw UsageError("--tolerance must be >= 0");
    tol = q.get_d();
  }
  const ContactSet set = read_contact_file(args.positionals()[0], ReadOptions{args.has("--as-double")});
  const bool pairs = args.has("--pairs");
  if (args.has("--json") && !args.has("--shadow")) throw UsageError("--json goes with --shadow");
  if (args.has("--shadow")) {
    if (engine != "fast") throw UsageError("--shadow runs with --engine fast");
    const fast::ShadowReport r = fast::run_shadow(set, tol, pairs);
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
  EngineStats es;
  const EngineStats* esp = nullptr;
  std::optional<WrenchTable> table;
  if (engine == "exact" || engine == "brute") table.emplace(set);
  with_output(args, [&](std::ostream& os) {
    GraspOut out(os);
    if (args.has("--margins"))  // each line "i j k MARGIN DECIMAL": verify reads it with --columns 1,2,3
      out.annotate = [&](const std::uint32_t* g, std::size_t size) {
        const Q m = grasp_margin(set, Grasp(g, g + size));
        return " " + m.get_str() + " " + to_decimal(m);
      };
    auto triple = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { out.put({i, j, k}); };
    if (engine == "exact") {
      esp = &es;
      if (pairs)
        for (const auto& [j, k] : exact_fc_pairs(*table, &es)) out.put({j, k});
      else
        exact_fc_triples(*table, triple, &es);
    } else if (engine == "brute") {
      if (pairs)
        for (const auto& [j, k] : fc_pairs(*table)) out.put({j, k});
      else
        for_each_fc_triple(*table, triple);
    } else if (engine == "fast") {
      esp = &es;
      if (pairs)
        for (const auto& [j, k] : fast::fast_fc_pairs(set, tol, &es)) out.put({j, k});
      else
        fast::fast_fc_triples(set, tol, triple, &es);
    } else {
      if (pairs)
        for (const auto& [j, k] : fast::double_fc_pairs(set, tol)) out.put({j, k});
      else
        for (const auto& [i, j, k] : fast::double_fc_triples(set, tol)) out.put({i, j, k});
    }
  });
  if (args.has("--stats"))
    print_stats(engine, esp, table ? &table->stats : nullptr,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}

}  // namespace exactgrasp::cli
