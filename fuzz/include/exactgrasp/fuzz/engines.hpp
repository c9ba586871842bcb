// The engines the fuzz library cannot link itself: the floating-point engines (fast/) and outside
// commands, whose output is parsed with verify/grasp_list.hpp. Header-only on purpose: include it
// where exactgrasp_fast and exactgrasp_verify are linked (the command, the tests, the libFuzzer
// harness).
#pragma once
#include <algorithm>
#include <cstdio>
#include <string>

#include "exactgrasp/fast/double_brute.hpp"
#include "exactgrasp/fast/fast_engine.hpp"
#include "exactgrasp/fuzz/differential.hpp"
#include "exactgrasp/verify/grasp_list.hpp"
#include "exactgrasp/verify/report_reader.hpp"

namespace exactgrasp::fuzz {

// The output-sensitive engine in doubles, |det| <= tolerance counted as 0.
inline EngineFn fast_engine(double tolerance) {
  return [tolerance](CaseContext& c) {
    Answer a;
    fast::fast_fc_triples(c.set(), tolerance, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
      a.triples.push_back({i, j, k});
    });
    a.pairs = fast::fast_fc_pairs(c.set(), tolerance);
    a.has_pairs = true;
    return a;
  };
}

// The brute force in doubles.
inline EngineFn double_brute_engine(double tolerance) {
  return [tolerance](CaseContext& c) {
    Answer a;
    a.triples = fast::double_fc_triples(c.set(), tolerance);
    a.pairs = fast::double_fc_pairs(c.set(), tolerance);
    a.has_pairs = true;
    return a;
  };
}

// Seconds as a person writes them: "10", "2.5", "0.001".
inline std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", s);
  return buf;
}

// What an outside command must print, for messages: the grasp-list format `format` describes.
inline std::string expected_output(const ReportFormat& format) {
  std::string s = "one FC triple per line, ";
  if (format.columns.empty())
    s += "3 contact indices";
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
// read as ReportReader reads verify's GRASPS with `format` (--header, --columns, --one-based).
// A nonzero exit status, a timeout or output the reader rejects is an Answer that failed.
inline EngineFn command_engine(std::string command, double timeout_seconds, ReportFormat format = {}) {
  format.arity = 3;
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
      a.message = "exit status " + std::to_string(r.exit_status) + err_tail();
    } else {
      try {
        ReportReader reader(std::string_view(r.out), "<stdout>", c.set(), format);
        while (reader.next()) a.triples.push_back({reader.indices()[0], reader.indices()[1], reader.indices()[2]});
        std::sort(a.triples.begin(), a.triples.end());
      } catch (const InputError& e) {
        a.status = Answer::Status::unparsable;
        a.message = e.what();
      }
    }
    return a;
  };
}

// Engines with the floating-point ones registered as "fast" and "double-brute".
inline Engines all_engines(double tolerance = 0) {
  Engines e;
  e.add("fast", fast_engine(tolerance), false);
  e.add("double-brute", double_brute_engine(tolerance), false);
  return e;
}

}  // namespace exactgrasp::fuzz
