// The fuzz engines beyond the exact ones: the registry's tolerant engines (fast/engines.hpp),
// the agreement of every exact verdict, and outside commands, whose output is parsed with
// verify/grasp_list.hpp. Header-only on purpose: include it where exactgrasp_fast and
// exactgrasp_verify are linked (the command, the tests, the libFuzzer harness).
#pragma once
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include "exactgrasp/fast/engines.hpp"
#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/fuzz/differential.hpp"
#include "exactgrasp/verify/checker.hpp"
#include "exactgrasp/verify/grasp_list.hpp"
#include "exactgrasp/verify/grasp_writer.hpp"
#include "exactgrasp/verify/verify.hpp"
#include "exactgrasp/verify/report_reader.hpp"

namespace exactgrasp::fuzz {

// Everything exactgrasp says about one grasp, for every triple and pair: the exact margin's sign,
// explain's verdict, the certificate's verdict and the standalone checker's core on it. They must
// agree (else the Answer failed, naming the grasp and what each said); the FC set they agree on is
// the answer, compared with the engines' ("agree:brute", docs/fuzzing.md).
inline Answer agreement(const ContactSet& set) {
  Answer a;
  a.has_pairs = true;
  const auto n = static_cast<std::uint32_t>(set.size());
  std::vector<Certificate> certs[2];
  std::vector<Grasp> grasps[2];
  std::vector<char> margin_fc[2], explain_fc[2];
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      for (std::uint32_t k = j; k < n; ++k) {
        const Grasp g = k == j ? Grasp{i, j} : Grasp{i, j, k};
        const int s = k == j ? 0 : 1;
        grasps[s].push_back(g);
        margin_fc[s].push_back(sgn(grasp_margin(set, g)) > 0);
        explain_fc[s].push_back(explain_grasp(set, g).fc);
        certs[s].push_back(certify(set, g));
      }
  for (int s = 0; s < 2; ++s) {
    const std::vector<std::string> held = check_certificates(set, certs[s], s == 0 ? 2 : 3);
    for (std::size_t x = 0; x < grasps[s].size(); ++x) {
      const bool m = margin_fc[s][x], e = explain_fc[s][x], c = certs[s][x].fc, ok = held[x].empty();
      if (m != e || m != c || !ok) {
        a.status = Answer::Status::failed;
        a.message = "grasp " + format_grasp(grasps[s][x]) +
                    ": margin " + (m ? "> 0" : "<= 0") + ", explain " + (e ? "FC" : "not FC") + ", certificate " +
                    (c ? "FC" : "not FC") + (ok ? "" : " (the checker refuses it: " + held[x] + ")");
        return a;
      }
      if (!m) continue;
      if (s == 0)
        a.pairs.push_back({grasps[s][x][0], grasps[s][x][1]});
      else
        a.triples.push_back({grasps[s][x][0], grasps[s][x][1], grasps[s][x][2]});
    }
  }
  return a;
}

// Seconds as a person writes them: "10", "2.5", "0.001".
inline std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", s);
  return buf;
}

// What an outside command must print, for messages: the grasp-list format `format` describes.
inline std::string expected_output(const ReportFormat& format) {
  std::string s = format.arity == 2 ? "one FC pair per line, " : "one FC triple per line, ";
  if (format.columns.empty())
    s += format.arity == 2 ? "2 contact indices" : "3 contact indices";
  else {
    s += "the contact indices in columns";
    for (const auto& c : format.columns) s += " " + c;
    s += " (--columns)";
  }
  s += format.one_based ? ", counted from 1 (--one-based)" : ", counted from 0 (--one-based for 1-based)";
  s += format.header ? ", after one header line (--header)" : " (--header if the first line names the columns)";
  return s;
}

// An outside command (run_command): its stdout must be a grasp list of triples (docs/formats.md),
// or of pairs if `format.arity` is 2 (suite run --pairs), read as ReportReader reads verify's
// GRASPS with `format` (--header, --columns, --one-based).
// A nonzero exit status, a timeout or output the reader rejects is an Answer that failed.
inline EngineFn command_engine(std::string command, double timeout_seconds, ReportFormat format = {}) {
  if (format.arity != 2) format.arity = 3;
  return [command, timeout_seconds, format](CaseContext& c) {
    Answer a;
    const CommandResult r = run_command(command, c.set(), c.scratch_dir().empty() ? "/tmp" : c.scratch_dir(),
                                        timeout_seconds);
    auto err_tail = [&] {
      std::string e = r.err.substr(0, 300);
      std::replace(e.begin(), e.end(), '\n', ' ');
      return e.empty() ? std::string() : " (stderr: " + e + ")";
    };
    if (!r.started) {
      a.status = Answer::Status::failed;
      a.message = "could not start /bin/sh";
    } else if (r.timed_out) {
      a.status = Answer::Status::timeout;
      a.message = "no answer within " + seconds_text(timeout_seconds) + " s (--timeout)";
    } else if (r.exit_status != 0) {
      a.status = Answer::Status::failed;
      // 128 + N: killed by signal N (the shell's status for a child that died so, too).
      const int sig = r.exit_status - 128;
      a.message = "exit status " + std::to_string(r.exit_status) +
                  (sig >= 1 && sig <= 64 ? " (signal " + std::to_string(sig) + ": " + strsignal(sig) + ")" : "") +
                  err_tail();
    } else {
      try {
        ReportReader reader(std::string_view(r.out), "<stdout>", c.set(), format);
        while (reader.next())
          if (format.arity == 2)
            a.pairs.push_back({reader.indices()[0], reader.indices()[1]});
          else
            a.triples.push_back({reader.indices()[0], reader.indices()[1], reader.indices()[2]});
        std::sort(a.triples.begin(), a.triples.end());
        std::sort(a.pairs.begin(), a.pairs.end());
        a.has_pairs = format.arity == 2;
      } catch (const InputError& e) {
        a.status = Answer::Status::unparsable;
        a.message = e.what();
      }
    }
    return a;
  };
}

// The anchors (smallest contact index of a triple) a large case is compared on by the @anchors
// engines: 0, n/4, n/2, 3n/4 and n − 3, without repeats (none below 3 contacts).
inline std::vector<std::uint32_t> sampled_anchors(std::uint32_t n) {
  std::vector<std::uint32_t> a;
  if (n < 3) return a;
  for (std::uint32_t x : {0u, n / 4, n / 2, 3 * (n / 4), n - 3})
    if (x + 2 < n && std::find(a.begin(), a.end(), x) == a.end()) a.push_back(x);
  std::sort(a.begin(), a.end());
  return a;
}

// The FC triples whose smallest index is a sampled anchor: by the output-sensitive engine run on
// those anchors alone (EnumerationOptions::anchors, the shards' mechanism) with the (c) sweep
// `sweep` ("exact@anchors": adaptive; "tree@anchors": the halfplane structure on every arc), or by
// the brute force over the triples {a, j, k} ("brute@anchors": n² tests an anchor, so cases of
// thousands of contacts can be checked).
inline Answer anchored_engine(CaseContext& c, std::optional<CSweepMode> sweep) {
  Answer a;
  const auto n = static_cast<std::uint32_t>(c.set().size());
  const WrenchTable& t = c.table();
  for (const std::uint32_t anchor : sampled_anchors(n)) {
    if (!sweep) {
      for (std::uint32_t j = anchor + 1; j < n; ++j)
        for (std::uint32_t k = j + 1; k < n; ++k) {
          const std::uint32_t g[3] = {anchor, j, k};
          if (is_force_closure(t, g)) a.triples.push_back({anchor, j, k});
        }
      continue;
    }
    EnumerationOptions opt;
    opt.anchors = AnchorRange{anchor, anchor + 1};
    opt.c_sweep = *sweep;
    auto sink = make_triple_sink(GraspFormat::kText, n, 0);
    std::string text;
    exact_enumerate(t, 1, *sink, [&](std::string_view b) { text.append(b); }, opt);
    for (const auto& g : read_grasp_list(text, "<engine>", 3, n).grasps)
      a.triples.push_back({g.indices[0], g.indices[1], g.indices[2]});
  }
  return a;
}

// Engines with the registry's tolerant ones (fast, double-brute) added, with `tolerance`.
inline Engines all_engines(double tolerance = 0) {
  Engines e;
  for (const EngineEntry& t : engines())
    if (!t.exact) e.add(t.name, registry_engine(t, tolerance), false);
  e.add("agree", [](CaseContext& c) { return agreement(c.set()); }, true);
  e.add("exact@anchors", [](CaseContext& c) { return anchored_engine(c, CSweepMode::adaptive); }, true);
  e.add("tree@anchors", [](CaseContext& c) { return anchored_engine(c, CSweepMode::tree); }, true);
  e.add("brute@anchors", [](CaseContext& c) { return anchored_engine(c, std::nullopt); }, true);
  return e;
}

}  // namespace exactgrasp::fuzz
