#include "io.hpp"

#include "exactgrasp/verify/grasp_list.hpp"

namespace exactgrasp::cli {

std::vector<ReportedGrasp> load_grasps(const std::string& path, std::size_t arity, std::size_t n) {
  std::vector<ReportedGrasp> out;
  for (auto& g : read_grasp_file(path, arity, n).grasps) out.push_back({g.indices, g.line});
  return out;
}

}  // namespace exactgrasp::cli
