// The engine's counters (EngineStats), each listed once below: the struct, `add_stats` (the sum
// over per-thread engines) and `stats_text` (the engine's lines of `enumerate --stats`) are all
// generated from these lists, so a new counter is one line here.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

#include "exactgrasp/engine/decisions.hpp"

namespace exactgrasp {

// The sources of FC triples, in the order of the --stats table: X(id, name).
#define EXACTGRASP_ENGINE_SOURCES(X)                                                    \
  X(kCrossing, "(a) fan crossing")                                                      \
  X(kOnPlane, "(b) wrench on the anchor plane inside -F_i")                             \
  X(kSpan, "(b) anchor edge in the plane of a fan (tested)")                            \
  X(kCone, "(c) -w_il inside F_j + F_k")                                                \
  X(kB1i, "(b) b1-i: A.1 and A.2 (and C2)")                                             \
  X(kB1ii, "(b) b1-ii: A.1, A.2 on a mixed fan")                                        \
  X(kB2ii, "(b) b2-ii: A.3")                                                            \
  X(kB2iii, "(b) b2-iii: A.4")                                                          \
  X(kEdge, "(b) a on F_l's boundary: projections along a")                              \
  X(kPair, "FC pair + any third")

// The per-source counters, the columns of the --stats table: X(name, column title).
//   proposed: proposals by each source, none with an FC pair: (a) and (c) count repeats (a pair
//             proposed by several wrench pairs); the (b) sources count, per anchor and contact
//             they mark, its partners.
//   found:    FC triples each source proposed;  only: FC triples only that source proposed.
#define EXACTGRASP_ENGINE_STATS_BY_SOURCE(X) X(proposed, "proposed") X(found, "found") X(only, "only it")

// The scalar counters: X(type, name, line, summed, before, after).
//   line    the engine line of --stats that prints it (1–5, see stats_text), 0: not printed;
//           on its line the counters print in this order
//   summed  add_stats adds it up over per-thread engines (false: the first engine's alone, the
//           FC pairs, which the others copy)
//   before  the text before its value on its line (a count prints as %llu, a time as "%.3f s"),
//   after   the text after it
// Times are seconds of one thread (summed over threads: CPU time).
#define EXACTGRASP_ENGINE_STATS(X)                                                                      \
  /* FC triples and FC pairs */                                                                         \
  X(std::uint64_t, triples, 1, true, "FC triples ", "")                                                 \
  X(std::uint64_t, pairs, 1, false, ", FC pairs ", "")                                                  \
  /* distinct candidate triples; of those, settled by the exact brute-force test; refused by it */      \
  X(std::uint64_t, candidates, 1, true, ", candidate triples ", "")                                     \
  X(std::uint64_t, tested, 1, true, " (tested exactly ", "")                                            \
  X(std::uint64_t, rejected, 1, true, ", rejected ", ")")                                               \
  /* dependent w_il, w_ir (frictionless anchor) */                                                      \
  X(std::uint64_t, anchors_without_frame, 1, true, ", anchors without frame ", "")                      \
  /* (anchor, later contact m) with F_m ⊆ F_i, left out */                                              \
  X(std::uint64_t, inside_anchor, 1, true, ", later contacts inside an anchor's cone left out ", "")    \
  /* FC-pair candidates (the pairs' exact tests) */                                                     \
  X(std::uint64_t, pair_candidates, 0, false, "", "")                                                   \
  /* Case (b): the source's time (rows: classes, rows, arcs; wholesale: the marking) and that of */     \
  /* the exact tests of (b)-only candidates (inside seconds_rows); the row evaluations of A.1–A.4; */   \
  /* the exact tests of candidates only (b) proposed (wholesale: every (b) candidate; rows: only */     \
  /* anchors without a frame, and contacts with a mismatch below, docs/engine.md) and how many of */    \
  /* those the test refused; rows refusing a wrench the arc proposed; contacts l (a ∈ span(F_l)) */     \
  /* whose seed row (A.1, or the at-A class of C3) disagrees with the geometric split (in RI(F_l) */    \
  /* / on its boundary / outside). Exact kernels: both never. A b1-i arc wrench whose A.2 row */        \
  /* refuses it, and a contact whose split the row disagrees with, are proposed with every */           \
  /* partner and tested (the wholesale source for that contact), not dropped. */                        \
  X(double, seconds_case_b, 2, true, "(b): source ", "")                                                \
  X(double, seconds_b_tests, 2, true, ", its exact tests ", "")                                         \
  X(std::uint64_t, b_row_evaluations, 2, true, "; row evaluations ", "")                                \
  X(std::uint64_t, b_tested, 2, true, ", exact tests of (b)-only candidates ", "")                      \
  X(std::uint64_t, b_rejected, 2, true, " (rejected ", ")")                                             \
  X(std::uint64_t, b_arc_row_mismatch, 2, true, ", rows refusing an arc's wrench ", "")                 \
  X(std::uint64_t, b_a1_row_mismatch, 2, true, ", contacts whose A.1 row disagrees with the split ", "") \
  /* the FC pairs' time, the triples' time */                                                           \
  X(double, seconds_pairs, 3, false, "time: pairs ", "")                                                \
  X(double, seconds_triples, 3, true, ", triples ", "")                                                 \
  /* wrenches looked at by the (c) scans (FC-pair ones skipped), and those the (c) structure */         \
  /* reported */                                                                                        \
  X(std::uint64_t, wedge_scanned, 3, true, "; (c) sweep looked at ", " wrenches")                       \
  /* (c) by halfplane range reporting: anchors that built the structure, arcs answered through */       \
  /* it, of those abandoned for the scan (over budget), and the orientations it asked (build + */       \
  /* queries) */                                                                                        \
  X(std::uint64_t, c_tree_anchors, 4, true, "(c) by halfplane range reporting: anchors ", "")           \
  X(std::uint64_t, c_tree_queries, 4, true, ", arcs ", "")                                              \
  X(std::uint64_t, c_tree_abandoned, 4, true, " (abandoned for the scan ", ")")                         \
  X(std::uint64_t, c_tree_work, 4, true, ", orientations ", "")                                         \
  /* the triples' time by phase: (b) and the angular order, (a) crossings (the β order included), */    \
  /* (c) sweeps, and the rows (exact tests of uncertain candidates, and the output) */                  \
  X(double, seconds_order, 5, true, "triples by phase: (b) and angular order ", "")                     \
  X(double, seconds_crossings, 5, true, ", (a) crossings ", "")                                         \
  X(double, seconds_cones, 5, true, ", (c) sweeps ", "")                                                \
  X(double, seconds_rows, 5, true, ", rows (exact tests, output) ", "")

// Where each FC triple came from, and what the engine did, for --stats.
struct EngineStats {
  enum Source : unsigned {
#define EXACTGRASP_X(id, name) id,
    EXACTGRASP_ENGINE_SOURCES(EXACTGRASP_X)
#undef EXACTGRASP_X
    kSources
  };
  static constexpr const char* kSourceNames[kSources] = {
#define EXACTGRASP_X(id, name) name,
      EXACTGRASP_ENGINE_SOURCES(EXACTGRASP_X)
#undef EXACTGRASP_X
  };
#define EXACTGRASP_X(name, title) std::uint64_t name[kSources] = {};
  EXACTGRASP_ENGINE_STATS_BY_SOURCE(EXACTGRASP_X)
#undef EXACTGRASP_X
#define EXACTGRASP_X(type, name, line, summed, before, after) type name = 0;
  EXACTGRASP_ENGINE_STATS(EXACTGRASP_X)
#undef EXACTGRASP_X
  // (b): the row evaluations per condition (their sum is b_row_evaluations).
  std::uint64_t b_evaluations[static_cast<unsigned>(Condition::kCount)] = {};
};

// Adds the counters of a per-thread engine into `into` (times add up as CPU time); the FC pairs'
// counters stay the first engine's.
inline void add_stats(EngineStats& into, const EngineStats& s) {
#define EXACTGRASP_X(name, title) \
  for (unsigned k = 0; k < EngineStats::kSources; ++k) into.name[k] += s.name[k];
  EXACTGRASP_ENGINE_STATS_BY_SOURCE(EXACTGRASP_X)
#undef EXACTGRASP_X
#define EXACTGRASP_X(type, name, line, summed, before, after) \
  if constexpr (summed) into.name += s.name;
  EXACTGRASP_ENGINE_STATS(EXACTGRASP_X)
#undef EXACTGRASP_X
  for (unsigned c = 0; c < static_cast<unsigned>(Condition::kCount); ++c) into.b_evaluations[c] += s.b_evaluations[c];
}

namespace detail {
// One value of --stats: a count as %llu, a time as "%.3f s".
inline void stats_value(std::string& out, std::uint64_t v) { out += std::to_string(v); }
inline void stats_value(std::string& out, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f s", v);
  out += buf;
}
// The scalar counters of one --stats line, each with its text, as one line.
inline void stats_line(std::string& out, const EngineStats& s, int line) {
  out += "stats: ";
#define EXACTGRASP_X(type, name, l, summed, before, after) \
  if (l == line) {                                         \
    out += before;                                         \
    stats_value(out, s.name);                              \
    out += after;                                          \
  }
  EXACTGRASP_ENGINE_STATS(EXACTGRASP_X)
#undef EXACTGRASP_X
  out += '\n';
}
}  // namespace detail

// The engine's lines of `enumerate --stats` (docs/formats.md): the totals (line 1), the table of
// sources, (b) (line 2) and its row evaluations by condition, the times and the (c) sweep (3),
// (c) by halfplane range reporting (4), the triples' time by phase (5).
inline std::string stats_text(const EngineStats& s) {
  std::string out;
  char buf[160];
  detail::stats_line(out, s, 1);
  std::snprintf(buf, sizeof buf, "stats: %-46s", "case");
  out += buf;
#define EXACTGRASP_X(name, title) std::snprintf(buf, sizeof buf, " %12s", title), out += buf;
  EXACTGRASP_ENGINE_STATS_BY_SOURCE(EXACTGRASP_X)
#undef EXACTGRASP_X
  out += '\n';
  for (unsigned k = 0; k < EngineStats::kSources; ++k) {
    std::snprintf(buf, sizeof buf, "stats: %-46s", EngineStats::kSourceNames[k]);
    out += buf;
#define EXACTGRASP_X(name, title) \
  std::snprintf(buf, sizeof buf, " %12llu", static_cast<unsigned long long>(s.name[k])), out += buf;
    EXACTGRASP_ENGINE_STATS_BY_SOURCE(EXACTGRASP_X)
#undef EXACTGRASP_X
    out += '\n';
  }
  detail::stats_line(out, s, 2);
  out += "stats: (b) row evaluations by condition:";
  for (unsigned c = 0; c < static_cast<unsigned>(Condition::kCount); ++c)
    if (s.b_evaluations[c]) {
      out += ' ';
      out += kConditionNames[c];
      out += ' ';
      detail::stats_value(out, s.b_evaluations[c]);
      out += ';';
    }
  out += '\n';
  for (int line = 3; line <= 5; ++line) detail::stats_line(out, s, line);
  return out;
}

namespace detail {
// A JSON string literal of `text` (quotes, backslashes and control characters escaped).
inline void json_string(std::string& out, const char* text) {
  out += '"';
  for (const char* c = text; *c; ++c) {
    const auto u = static_cast<unsigned char>(*c);
    if (*c == '"' || *c == '\\') out += '\\', out += *c;
    else if (u < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else
      out += *c;
  }
  out += '"';
}
// A source's enum name as a JSON key: kOnPlane -> on_plane, kB2iii -> b2iii.
inline std::string source_key(const char* id) {
  std::string key;
  for (const char* c = id + 1; *c; ++c) {  // past the leading 'k'
    if (*c >= 'A' && *c <= 'Z') {
      if (!key.empty()) key += '_';
      key += static_cast<char>(*c - 'A' + 'a');
    } else
      key += *c;
  }
  return key;
}
inline void json_value(std::string& out, std::uint64_t v) { out += std::to_string(v); }
inline void json_value(std::string& out, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  out += buf;
}
}  // namespace detail

// The same counters as stats_text, as one JSON object (`enumerate --stats-json`, docs/formats.md):
// "sources" (one object per source, in the table's order: its key, its name and the per-source
// counters), "counters" (every scalar counter by name; times in seconds) and "b_evaluations"
// (the row evaluations per condition, by the condition's name).
inline std::string stats_json(const EngineStats& s) {
  std::string out = "{\"sources\":[";
  static constexpr const char* ids[EngineStats::kSources] = {
#define EXACTGRASP_X(id, name) #id,
      EXACTGRASP_ENGINE_SOURCES(EXACTGRASP_X)
#undef EXACTGRASP_X
  };
  for (unsigned k = 0; k < EngineStats::kSources; ++k) {
    out += k ? ",{\"key\":" : "{\"key\":";
    detail::json_string(out, detail::source_key(ids[k]).c_str());
    out += ",\"name\":";
    detail::json_string(out, EngineStats::kSourceNames[k]);
#define EXACTGRASP_X(name, title) out += ",\"" #name "\":", detail::json_value(out, s.name[k]);
    EXACTGRASP_ENGINE_STATS_BY_SOURCE(EXACTGRASP_X)
#undef EXACTGRASP_X
    out += '}';
  }
  out += "],\"counters\":{";
  bool first = true;
#define EXACTGRASP_X(type, name, line, summed, before, after) \
  out += first ? "\"" #name "\":" : ",\"" #name "\":";          \
  first = false;                                               \
  detail::json_value(out, s.name);
  EXACTGRASP_ENGINE_STATS(EXACTGRASP_X)
#undef EXACTGRASP_X
  out += "},\"b_evaluations\":{";
  for (unsigned c = 0; c < static_cast<unsigned>(Condition::kCount); ++c) {
    if (c) out += ',';
    detail::json_string(out, kConditionNames[c]);
    out += ':';
    detail::json_value(out, s.b_evaluations[c]);
  }
  out += "}}";
  return out;
}

}  // namespace exactgrasp
