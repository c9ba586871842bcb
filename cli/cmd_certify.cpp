// exactgrasp certify
#include "io.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/certificate_io.hpp"

namespace exactgrasp::cli {

int cmd_certify(Args& args) {
  args.flag("--pairs");
  args.option("-o");
  args.parse();
  args.expect_positionals(1, 2, "CONTACTS [GRASPS]");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const std::size_t arity = args.has("--pairs") ? 2 : 3;
  std::vector<Grasp> grasps;
  if (args.positionals().size() == 2) {
    for (auto& g : load_grasps(args.positionals()[1], arity, set.size())) grasps.push_back(g.grasp);
  } else {
    const auto n = static_cast<std::uint32_t>(set.size());
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j) {
        if (arity == 2) {
          grasps.push_back({i, j});
          continue;
        }
        for (std::uint32_t k = j + 1; k < n; ++k) grasps.push_back({i, j, k});
      }
  }
  with_output(args, [&](std::ostream& os) {
    for (const auto& g : grasps) os << certificate_json_line(certify(set, g)) << '\n';
  });
  return 0;
}

}  // namespace exactgrasp::cli
