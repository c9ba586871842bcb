#include "io.hpp"

#include "exactgrasp/verify/grasp_list.hpp"

namespace exactgrasp::cli {

std::vector<ReportedGrasp> load_grasps(const std::string& path, std::size_t arity, std::size_t n) {
  std::vector<ReportedGrasp> out;
  for (auto& g : read_grasp_file(path, arity, n).grasps) out.push_back({g.indices, g.line});
  return out;
}

unsigned parse_count(const std::string& text, const char* option, unsigned lo, unsigned hi) {
  unsigned v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || v < lo || v > hi)
    throw UsageError(std::string(option) + ": expected an integer from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", got '" + text + "'");
  return v;
}

std::optional<std::pair<unsigned, unsigned>> shard_option(const Args& args) {
  const auto sh = args.value("--shard");
  if (!sh) return std::nullopt;
  const auto slash = sh->find('/');
  if (slash == std::string::npos) throw UsageError("--shard: expected K/N (0 <= K < N), got '" + *sh + "'");
  const unsigned N = parse_count(sh->substr(slash + 1), "--shard (N of K/N)", 1, 1u << 20);
  const unsigned k = parse_count(sh->substr(0, slash), "--shard (K of K/N)", 0, N - 1);
  return std::pair{k, N};
}

}  // namespace exactgrasp::cli
