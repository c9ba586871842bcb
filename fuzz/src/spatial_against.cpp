#include "exactgrasp/fuzz/spatial_against.hpp"

#include <chrono>
#include <ostream>
#include <set>
#include <stdexcept>

#include "exactgrasp/exact/output_file.hpp"
#include "exactgrasp/fuzz/differential.hpp"
#include "exactgrasp/fuzz/spatial_families.hpp"
#include "exactgrasp/spatial/enumerate.hpp"
#include "exactgrasp/verify/grasp_list.hpp"

namespace exactgrasp::fuzz {

namespace {

using Grasps = std::set<std::vector<std::uint32_t>>;

std::string vec(const spatial::Vec3& v) {
  return "[\"" + to_text(v[0]) + "\", \"" + to_text(v[1]) + "\", \"" + to_text(v[2]) + "\"]";
}

Grasps truth(const spatial::SpatialSet& set, std::size_t fingers) {
  Grasps out;
  spatial::for_each_grasp(spatial::prepare(set), fingers, [&](std::span<const std::uint32_t> g, const spatial::Decision<6>& d) {
    if (d.fc) out.emplace(g.begin(), g.end());
  });
  return out;
}

// One run of the command on `set`: its grasps, or the problem with the run.
struct Run {
  Grasps grasps;
  std::string problem;
};
Run run_tool(const SpatialAgainstOptions& o, const spatial::SpatialSet& set, const std::string& scratch) {
  std::string cmd = o.command;
  const std::string path = scratch + "/contacts.json";
  write_file_atomic(path, spatial_json(set));
  for (std::size_t at; (at = cmd.find("{contacts}")) != std::string::npos;) cmd.replace(at, 10, quote_for_shell(path));
  const CommandResult r = run_shell(cmd, o.timeout);
  Run out;
  if (!r.started) out.problem = "the command could not be started";
  else if (r.timed_out) out.problem = "timed out";
  else if (r.exit_status != 0) out.problem = "exit status " + std::to_string(r.exit_status);
  if (!out.problem.empty()) return out;
  try {
    for (const auto& g : read_grasp_list(r.out, "<output>", o.fingers, set.size()).grasps) {
      std::vector<std::uint32_t> s(g.indices.begin(), g.indices.end());
      std::sort(s.begin(), s.end());
      out.grasps.insert(s);
    }
  } catch (const InputError& e) {
    out.problem = std::string("unreadable output: ") + e.what();
  }
  return out;
}

// Whether the tool still differs from the truth on `set` (fills the finding's lists).
bool differs(const SpatialAgainstOptions& o, const spatial::SpatialSet& set, const std::string& scratch,
             SpatialFinding* f, std::uint64_t* runs) {
  ++*runs;
  const Run r = run_tool(o, set, scratch);
  f->missing.clear();
  f->extra.clear();
  f->problem = r.problem;
  if (!r.problem.empty()) return true;
  const Grasps t = truth(set, o.fingers);
  for (const auto& g : t)
    if (!r.grasps.count(g)) f->missing.push_back(g);
  for (const auto& g : r.grasps)
    if (!t.count(g)) f->extra.push_back(g);
  return !f->missing.empty() || !f->extra.empty();
}

std::string grasp_text(const std::vector<std::uint32_t>& g) {
  std::string s;
  for (auto i : g) s += (s.empty() ? "" : " ") + std::to_string(i);
  return s;
}

}  // namespace

std::string spatial_json(const spatial::SpatialSet& set) {
  std::string s = "{\"contacts\": [";
  for (std::size_t i = 0; i < set.size(); ++i) {
    const auto& c = set.contacts[i];
    s += i ? ",\n  " : "\n  ";
    s += "{\"p\": " + vec(c.p) + ", \"edges\": [";
    for (std::size_t k = 0; k < c.edges.size(); ++k) s += (k ? ", " : "") + vec(c.edges[k]);
    s += "]";
    if (!spatial::is_zero(c.normal)) s += ", \"n\": " + vec(c.normal);
    if (sgn(c.gamma) > 0) s += ", \"gamma\": \"" + to_text(c.gamma) + "\"";
    s += "}";
  }
  return s + "\n]}\n";
}

SpatialAgainstReport fuzz_spatial_against(const SpatialAgainstOptions& o, std::ostream& log) {
  std::vector<const SpatialFamily*> fams;
  for (const auto& f : spatial_families())
    if (o.families.empty() || std::find(o.families.begin(), o.families.end(), f.name) != o.families.end())
      fams.push_back(&f);
  if (fams.empty()) throw std::invalid_argument("no spatial family selected");
  SpatialAgainstReport rep;
  const std::string scratch = make_scratch_dir();
  struct Cleanup {
    std::string d;
    ~Cleanup() { remove_tree(d); }
  } cleanup{scratch};
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.seconds);
  std::set<std::string> found_in;  // one finding per family
  for (std::uint64_t k = 0; std::chrono::steady_clock::now() < end && found_in.size() < fams.size(); ++k) {
    const SpatialFamily& fam = *fams[k % fams.size()];
    if (found_in.count(fam.name)) continue;
    Rng rng(case_seed(o.seed, k));
    const std::size_t n = o.min_n + rng.below(o.max_n - o.min_n + 1);
    SpatialFinding f;
    f.family = fam.name;
    f.set = generate_spatial(fam, rng, n);
    f.original_n = n;
    ++rep.cases;
    if (!differs(o, f.set, scratch, &f, &rep.runs)) continue;
    // Shrink: drop contacts, one at a time, while the tool still differs (on the same kind of problem).
    for (bool progress = true; progress;) {
      progress = false;
      for (std::size_t c = 0; c < f.set.size() && f.set.size() > o.fingers; ++c) {
        SpatialFinding g = f;
        g.set.contacts.erase(g.set.contacts.begin() + static_cast<std::ptrdiff_t>(c));
        if (differs(o, g.set, scratch, &g, &rep.runs) && g.problem.empty() == f.problem.empty()) {
          f = std::move(g);
          progress = true;
          break;
        }
      }
    }
    differs(o, f.set, scratch, &f, &rep.runs);  // the lists of the final set
    found_in.insert(fam.name);
    log << "finding: family " << f.family << ", " << f.original_n << " contacts shrunk to " << f.set.size();
    if (!f.problem.empty()) log << ": " << f.problem;
    for (const auto& g : f.missing) log << "; missing " << grasp_text(g);
    for (const auto& g : f.extra) log << "; extra " << grasp_text(g);
    log << "\n";
    if (!o.out_dir.empty()) {
      const std::string base = o.out_dir + "/spatial-" + f.family + "-" + std::to_string(rep.findings.size());
      write_file_atomic(base + ".json", spatial_json(f.set));
      std::string note = "command: " + o.command + "\nfamily: " + f.family + "\nfingers: " + std::to_string(o.fingers) +
                         "\ncontacts: " + std::to_string(f.set.size()) + " (shrunk from " + std::to_string(f.original_n) + ")\n";
      if (!f.problem.empty()) note += "problem: " + f.problem + "\n";
      for (const auto& g : f.missing) note += "missing " + grasp_text(g) + "\n";
      for (const auto& g : f.extra) note += "extra " + grasp_text(g) + "\n";
      write_file_atomic(base + ".note", note);
    }
    rep.findings.push_back(std::move(f));
  }
  return rep;
}

}  // namespace exactgrasp::fuzz
