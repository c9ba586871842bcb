// fuzz --spatial --against CMD (docs/fuzzing.md "Spatial tools"): an outside 3-D force-closure tool
// run on the spatial families, its grasp lists compared with the exact spatial truth, and each
// difference shrunk (contacts removed while it persists) and written to a directory.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "exactgrasp/spatial/contact.hpp"

namespace exactgrasp::fuzz {

struct SpatialAgainstOptions {
  std::string command;             // "{contacts}": the path of a spatial JSON file (explicit edges)
  std::size_t fingers = 3;         // the grasps compared: fingers contacts each
  double seconds = 10;             // the campaign's time budget
  std::uint64_t seed = 1;
  std::size_t min_n = 3, max_n = 6;
  double timeout = 10;             // per run of the command
  std::vector<std::string> families;  // empty: all
  std::string out_dir;             // where findings go ("": not written)
};

struct SpatialFinding {
  std::string family;
  spatial::SpatialSet set;         // shrunk
  std::size_t original_n = 0;
  std::vector<std::vector<std::uint32_t>> missing, extra;  // FC grasps the tool missed / non-FC it listed
  std::string problem;             // "" or why the run itself failed (exit status, timeout, output)
};

struct SpatialAgainstReport {
  std::uint64_t cases = 0, runs = 0;
  std::vector<SpatialFinding> findings;
};

// The JSON the command reads: every contact with its exact edges, normal and gamma as strings.
std::string spatial_json(const spatial::SpatialSet& set);

SpatialAgainstReport fuzz_spatial_against(const SpatialAgainstOptions& options, std::ostream& log);

}  // namespace exactgrasp::fuzz
