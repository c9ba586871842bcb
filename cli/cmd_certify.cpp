// exactgrasp certify
#include "grasp_options.hpp"
#include "io.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/certificate_io.hpp"

namespace exactgrasp::cli {

int cmd_certify(Args& args) {
  args.flag("--pairs");
  args.option("-o");
  declare_grasp_format(args);
  args.parse();
  args.expect_positionals(1, 2, "CONTACTS [GRASPS]");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const std::size_t arity = args.has("--pairs") ? 2 : 3;
  const ReportFormat format = grasp_format(args, set, arity);
  std::vector<Grasp> grasps;
  if (args.positionals().size() == 2) {
    ReportReader reader(args.positionals()[1], set, format);
    while (reader.next()) grasps.emplace_back(reader.indices(), reader.indices() + arity);
  } else {
    if (format.header || format.one_based || format.ids || !format.columns.empty())
      throw UsageError("--header, --columns, --one-based and --ids describe GRASPS, which is not given");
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
