// exactgrasp fuzz: differential campaigns over the degenerate-configuration generators.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include <sys/resource.h>

#include "cli.hpp"
#include "grasp_options.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fuzz/campaign.hpp"
#include "exactgrasp/fuzz/engines.hpp"
#include "exactgrasp/fuzz/spatial_against.hpp"
#include "exactgrasp/fuzz/spatial_families.hpp"
#include "exactgrasp/spatial/contact.hpp"
#include "io.hpp"
#include <filesystem>
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) {
  g_signal = sig;
  g_stop = true;
}

void list_families(std::ostream& os) {
  os << "family            case condition / degeneracy it hits exactly\n";
  for (const auto& f : fuzz::families()) {
    if (f.near) continue;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%-17s ", f.name.c_str());
    os << buf << f.condition << "\n";
    if (!f.roles.empty()) os << "                  roles: " << f.roles << "\n";
  }
  os << "near-NAME         each family above moved off its degeneracy by an exact offset of relative\n"
        "                  size 2^-30 .. 2^-60, on either side of the boundary\n";
}

}  // namespace

std::uint64_t parse_count(const Args& args, const std::string& name, std::uint64_t dflt, std::uint64_t min) {
  const auto v = args.value(name);
  if (!v) return dflt;
  if (v->empty() || v->find_first_not_of("0123456789") != std::string::npos || v->size() > 18)
    throw UsageError(name + " expects a non-negative integer, got '" + *v + "'");
  const std::uint64_t x = std::stoull(*v);
  if (x < min) throw UsageError(name + " must be at least " + std::to_string(min));
  return x;
}

double parse_seconds(const std::string& name, const std::string& text) {
  const Q q = parse_rational(text, Where{"<command line>", 0, 0, name});
  // The value used is the double: check that, not the text (1e-400 is > 0 but rounds to 0).
  const double d = q.get_d();
  if (sgn(q) <= 0 || !(d >= 1e-3) || !(d <= 1e9))
    throw UsageError(name + " must lie between 0.001 and 1e9 seconds, got '" + text + "'");
  return d;
}

// fuzz --spatial --against CMD: an outside 3-D tool on the spatial families (docs/fuzzing.md
// "Spatial tools"): each difference from the exact spatial truth shrunk and written to --out.
int fuzz_spatial(const Args& args) {
  for (const auto& g : args.given())
    if (g != "--spatial" && g != "--against" && g != "--fingers" && g != "--seconds" && g != "--seed" && g != "--out" &&
        g != "--max-n" && g != "--min-n" && g != "--timeout" && g != "--family" && g != "--quiet")
      throw UsageError(g + " is not available with --spatial (docs/fuzzing.md \"Spatial tools\")");
  fuzz::SpatialAgainstOptions o;
  const auto cmd = args.value("--against");
  if (!cmd) throw UsageError("--spatial needs --against 'CMD {contacts}'");
  if (cmd->find("{contacts}") == std::string::npos)
    throw UsageError("--against: the command needs {contacts} (the path of the spatial JSON contact file)");
  o.command = *cmd;
  if (auto f = args.value("--fingers")) o.fingers = parse_count(*f, "--fingers", 2, 8);
  if (auto t = args.value("--seconds")) o.seconds = parse_seconds("--seconds", *t);
  if (auto t = args.value("--timeout")) o.timeout = parse_seconds("--timeout", *t);
  o.seed = parse_count(args, "--seed", 1);
  o.max_n = parse_count(args, "--max-n", 6, 2);
  o.min_n = parse_count(args, "--min-n", std::min<std::uint64_t>(3, o.max_n), 2);
  if (o.min_n > o.max_n) throw UsageError("--min-n must not exceed --max-n");
  if (o.min_n < o.fingers) o.min_n = std::min(o.fingers, o.max_n);
  if (auto f = args.value("--family")) {
    std::size_t pos = 0;
    while (pos <= f->size()) {
      std::size_t end = f->find(',', pos);
      if (end == std::string::npos) end = f->size();
      const std::string name = f->substr(pos, end - pos);
      bool known = false;
      for (const auto& fam : fuzz::spatial_families()) known = known || fam.name == name;
      if (!known) throw UsageError("unknown spatial family '" + name + "' (docs/spatial.md \"Fuzz families\")");
      o.families.push_back(name);
      pos = end + 1;
    }
  }
  if (auto d = args.value("--out")) {
    std::error_code ec;
    std::filesystem::create_directories(*d, ec);
    if (ec) throw OutputError("cannot create directory '" + *d + "': " + ec.message());
    o.out_dir = *d;
  }
  const auto rep = fuzz::fuzz_spatial_against(o, std::cerr);
  std::cout << "spatial cases " << rep.cases << " runs " << rep.runs << " findings " << rep.findings.size() << "\n";
  return rep.findings.empty() ? 0 : 1;
}

int cmd_fuzz(Args& args) {
  for (const char* f : {"--fresh", "--no-shrink", "--quiet", "--tolerate-zero", "--header", "--one-based", "--spatial"}) args.flag(f);
  for (const char* o : {"--family", "--engines", "--against", "--timeout", "--tolerance", "--seed", "--runs", "--seconds",
                        "--jobs", "--shard", "--out", "--max-n", "--min-n", "--record", "--keep", "--shrink-budget",
                        "--tolerate-margin", "--columns", "--fingers"})
    args.option(o);
  args.parse();
  args.expect_positionals(0, 0, "no positional arguments");
  if (args.has("--spatial")) return fuzz_spatial(args);
  if (args.value("--fingers")) throw UsageError("--fingers goes with --spatial");

  fuzz::CampaignOptions o;
  if (auto f = args.value("--family")) {
    if (*f == "list") {
      list_families(std::cout);
      return 0;
    }
    if (*f != "all") {
      std::size_t pos = 0;
      while (pos <= f->size()) {
        std::size_t end = f->find(',', pos);
        if (end == std::string::npos) end = f->size();
        const std::string name = f->substr(pos, end - pos);
        const fuzz::Family* fam = fuzz::find_family(name);
        if (!fam) throw UsageError("unknown family '" + name + "' (see --family list)");
        o.families.push_back(fam);
        pos = end + 1;
      }
    }
  }
  double tol = 0;
  std::string tol_text = "0";
  if (auto t = args.value("--tolerance")) {
    const Q q = parse_rational(*t, Where{"<command line>", 0, 0, "--tolerance"});
    if (sgn(q) < 0) throw UsageError("--tolerance must be >= 0");
    tol = q.get_d();
    tol_text = to_text(q);
  }
  fuzz::Engines engines = fuzz::all_engines(tol);
  std::string spec = args.value("--engines").value_or("");
  double timeout = 10;
  if (auto t = args.value("--timeout")) timeout = parse_seconds("--timeout", *t);
  std::string settings = "tolerance=" + tol_text;
  // The outside command's options: its tolerance band and its output format.
  const MarginTolerance band = tolerance_options(args);
  ReportFormat format;
  format.arity = 3;
  format.header = args.has("--header");
  format.one_based = args.has("--one-based");
  if (auto c = args.value("--columns")) format.columns = parse_column_list(*c);
  const bool outside_options = band.active() || format.header || format.one_based || !format.columns.empty();
  if (outside_options && !args.value("--against"))
    throw UsageError("--tolerate-margin, --tolerate-zero, --header, --columns and --one-based describe the outside "
                     "command of --against (give --against CMD)");
  if (auto cmd = args.value("--against")) {
    if (cmd->empty()) throw UsageError("--against needs a command, e.g. --against 'mytool {contacts}'");
    engines.add("cmd", fuzz::command_engine(*cmd, timeout, format), false);
    if (spec.empty()) spec = "cmd:exact";
    else if (spec.find("cmd:") == std::string::npos && spec.find(":cmd") == std::string::npos) spec += ",cmd:exact";
    settings += " command=" + *cmd;
    // (The settings identify the campaign's state file: the defaults add nothing, so the state
    // files of earlier campaigns still match.)
    if (band.band) settings += " tolerate-margin=" + band.band->get_str();
    if (band.zero) settings += " tolerate-zero";
    if (format.header) settings += " header";
    if (!format.columns.empty()) settings += " columns=" + *args.value("--columns");
    if (format.one_based) settings += " one-based";
    if (band.active())
      engines.set_tolerance([band](const ContactSet& set, std::span<const std::uint32_t> g) {
        return band.tolerates(grasp_margin(set, Grasp(g.begin(), g.end())));
      });
    o.expected_output = fuzz::expected_output(format);
    const unsigned base = format.one_based ? 1 : 0;
    o.describe = [base](const ContactSet& set, std::span<const std::uint32_t> g) {
      const GraspExplanation e = explain_grasp(set, Grasp(g.begin(), g.end()), base);
      return std::vector<std::string>{"reason " + e.key + ": " + e.reason,
                                      "margin " + e.margin.get_str() + " (~" + to_decimal(e.margin) + ")"};
    };
    if (format.one_based) {
      o.index_base = 1;
      o.renumber = [](const std::string& text) { return shift_contact_numbers(text, 1); };
    }
  }
  if (spec.empty()) spec = std::string(engine_entry(EngineKind::exact).name) + ":" + engine_entry(EngineKind::brute).name;
  try {
    o.pairs = fuzz::parse_pairs(spec, engines);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--engines: ") + e.what());
  }
  o.seed = parse_count(args, "--seed", 1);
  const bool has_runs = args.value("--runs").has_value(), has_secs = args.value("--seconds").has_value();
  if (has_runs && has_secs) throw UsageError("give --runs N or --seconds T, not both");
  o.runs = has_runs ? parse_count(args, "--runs", 0, 1) : (has_secs ? 0 : 1000);
  if (has_secs) o.seconds = parse_seconds("--seconds", *args.value("--seconds"));
  o.jobs = static_cast<unsigned>(parse_count(args, "--jobs", 1, 1));
  if (o.jobs > 256) throw UsageError("--jobs must be at most 256");
  if (auto s = args.value("--shard")) {
    const auto slash = s->find('/');
    auto num = [&](const std::string& t) -> unsigned {
      if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 9)
        throw UsageError("--shard expects k/N (0 <= k < N), got '" + *s + "'");
      return static_cast<unsigned>(std::stoul(t));
    };
    if (slash == std::string::npos) throw UsageError("--shard expects k/N (0 <= k < N), got '" + *s + "'");
    o.shard = num(s->substr(0, slash));
    o.shards = num(s->substr(slash + 1));
    if (o.shards == 0 || o.shard >= o.shards) throw UsageError("--shard expects k/N with 0 <= k < N, got '" + *s + "'");
  }
  o.gen.max_n = parse_count(args, "--max-n", 8, 1);
  o.gen.min_n = parse_count(args, "--min-n", std::min<std::uint64_t>(3, o.gen.max_n), 1);
  if (o.gen.min_n > o.gen.max_n) throw UsageError("--min-n must not exceed --max-n");
  // Large cases are for the @anchors engines (brute is cubic in n); the generators reach any n.
  if (o.gen.max_n > 10000) throw UsageError("--max-n must be at most 10000");
  o.out_dir = args.value("--out").value_or("");
  o.resume = !args.has("--fresh");
  o.shrink = !args.has("--no-shrink");
  o.shrink_budget = parse_count(args, "--shrink-budget", args.value("--against") ? 300 : 2000);
  o.record_expected = parse_count(args, "--record", 2);
  o.keep_per_family = parse_count(args, "--keep", 0);
  if (o.keep_per_family && o.out_dir.empty()) throw UsageError("--keep needs --out DIR");
  o.progress = !args.has("--quiet");
  o.settings = settings;
  o.tolerance = tol;
  o.stop = &g_stop;

  // A signal ends the campaign gracefully: the workers stop, the state is saved.
  const auto old_int = std::signal(SIGINT, on_signal);
  const auto old_term = std::signal(SIGTERM, on_signal);
  struct Restore {
    void (*i)(int), (*t)(int);
    ~Restore() {
      std::signal(SIGINT, i);
      std::signal(SIGTERM, t);
    }
  } restore{old_int, old_term};
  fuzz::CampaignResult r;
  try {
    r = fuzz::run_campaign(o, engines, std::cerr);
  } catch (const OutputError& e) {
    throw OutputError(std::string(e.what()) +
                      " (the campaign stopped; its state file keeps every case completed before: --resume "
                      "continues)");
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }

  // The summary, on stdout.
  std::cout << "fuzz: seed " << o.seed << ", shard " << o.shard << "/" << o.shards << ", families "
            << (o.families.empty() ? "all" : std::to_string(o.families.size())) << ", contacts " << o.gen.min_n << ".."
            << o.gen.max_n << "\n";
  char buf[200];
  std::snprintf(buf, sizeof buf, "cases %llu (this run %llu in %.2f s, %.0f cases/s%s)\n",
                static_cast<unsigned long long>(r.cases), static_cast<unsigned long long>(r.cases_this_run), r.seconds,
                r.seconds > 0 ? static_cast<double>(r.cases_this_run) / r.seconds : 0.0,
                r.interrupted ? ", interrupted" : "");
  std::cout << buf;
  rusage ru{};
  if (r.cases_this_run && ::getrusage(RUSAGE_SELF, &ru) == 0) {
    const double cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                       1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    if (cpu > 0) {
      std::snprintf(buf, sizeof buf, "cpu %.2f s: %.0f cases per CPU-second (per core)\n", cpu,
                    static_cast<double>(r.cases_this_run) / cpu);
      std::cout << buf;
    }
  }
  for (const auto& p : o.pairs) {
    const auto& c = r.pairs[p.label()];
    std::cout << "pair " << p.label() << (p.strict ? " (must never differ)" : " (differences expected)") << ": differ "
              << c.differ << " of " << c.cases;
    if (c.failed) std::cout << " (failed runs " << c.failed << ")";
    if (c.tolerated || c.tolerated_grasps)
      std::cout << ", tolerated " << c.tolerated << " (cases differing only within " << band.describe() << "; "
                << c.tolerated_grasps << " grasps)";
    if (c.duplicates) std::cout << ", duplicate " << c.duplicates << " (cases listing a grasp more than once)";
    std::cout << "\n";
    for (const auto& [fam, n] : r.by_family[p.label()])
      if (n) std::cout << "  " << fam << " " << n << " of " << r.family_cases[fam] << "\n";
  }
  if (!o.out_dir.empty())
    std::cout << "corpus " << o.out_dir << ": " << r.recorded << " new case(s), " << r.duplicates
              << " already there\n";
  if (!r.stopped.empty()) {
    std::cout << "RESULT: stopped: the outside command's output is not in the expected format\n";
    std::cerr << "exactgrasp fuzz: stopped: " << r.stopped << "\n";
    return 2;
  }
  if (r.strict_failed) std::cout << "RESULT: a must-never-differ pair differed (see stderr and the corpus)\n";
  if (r.interrupted) {
    const int sig = g_signal.load() ? g_signal.load() : SIGINT;
    std::cout << "INTERRUPTED by signal " << sig << " (" << strsignal(sig) << "): "
              << (o.out_dir.empty() ? std::string("the campaign is incomplete")
                                    : "--resume with the same options continues it")
              << "\n";
    return 128 + sig;  // as the shell reports a process ended by that signal
  }
  return r.strict_failed ? 1 : 0;
}

}  // namespace exactgrasp::cli
