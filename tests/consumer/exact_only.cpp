// A consumer of the exact library alone: it links exactgrasp::exact (no fast, verify, fuzz or
// api) and includes every header of that target and of the engine package it brings
// (exactgrasp::engine: every part of Engine<K> is a header of its own), so none of them may
// need another library's headers (Eigen, fast/, verify/) or symbols.
#include <exactgrasp/engine/anchor_view.hpp>
#include <exactgrasp/engine/brute_force.hpp>
#include <exactgrasp/engine/candidates.hpp>
#include <exactgrasp/engine/case_a_crossings.hpp>
#include <exactgrasp/engine/case_b_rows.hpp>
#include <exactgrasp/engine/case_b_runs.hpp>
#include <exactgrasp/engine/case_c_cones.hpp>
#include <exactgrasp/engine/decisions.hpp>
#include <exactgrasp/engine/engine.hpp>
#include <exactgrasp/engine/engine_frame.hpp>
#include <exactgrasp/engine/engine_part.hpp>
#include <exactgrasp/engine/expensive_checks.hpp>
#include <exactgrasp/engine/halfplane_tree.hpp>
#include <exactgrasp/engine/pairs.hpp>
#include <exactgrasp/engine/point_class.hpp>
#include <exactgrasp/engine/seed_rows.hpp>
#include <exactgrasp/engine/sign_kernel.hpp>
#include <exactgrasp/engine/stats.hpp>
#include <exactgrasp/exact/anchor_frame.hpp>
#include <exactgrasp/exact/brute_force.hpp>
#include <exactgrasp/exact/certificate.hpp>
#include <exactgrasp/exact/conditions.hpp>
#include <exactgrasp/exact/conditions_stats.hpp>
#include <exactgrasp/exact/contact.hpp>
#include <exactgrasp/exact/engine.hpp>
#include <exactgrasp/exact/engine_frame.hpp>
#include <exactgrasp/exact/enumeration.hpp>
#include <exactgrasp/exact/error.hpp>
#include <exactgrasp/exact/exact_engine.hpp>
#include <exactgrasp/exact/explain.hpp>
#include <exactgrasp/exact/geometry.hpp>
#include <exactgrasp/exact/halfplane_tree.hpp>
#include <exactgrasp/exact/json_exact.hpp>
#include <exactgrasp/exact/oracle.hpp>
#include <exactgrasp/exact/output_file.hpp>
#include <exactgrasp/exact/rational.hpp>
#include <exactgrasp/exact/reader.hpp>
#include <exactgrasp/exact/triple_sink.hpp>
#include <exactgrasp/exact/wrench_table.hpp>
#include <iostream>

int main() {
  using namespace exactgrasp;
  const ContactSet set = read_contacts("0 0 1 0 1\n1 0 -1 0 1\n0 1 0 -1 1\n", "<exact_only>");
  const WrenchTable table(set);
  std::size_t triples = 0;
  exact_fc_triples(table, [&](std::uint32_t, std::uint32_t, std::uint32_t) { ++triples; });
  std::size_t brute = 0;
  for_each_fc_triple(table, [&](std::uint32_t, std::uint32_t, std::uint32_t) { ++brute; });
  std::cout << "exact_only: " << exact_fc_pairs(table).size() << " FC pair, " << triples << " FC triple, brute "
            << brute << "\n";
  return 0;
}
