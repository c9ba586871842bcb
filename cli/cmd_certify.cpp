// exactgrasp certify
#include "grasp_options.hpp"
#include "io.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/prover.hpp"

namespace exactgrasp::cli {

int cmd_certify(Args& args) {
  args.flag("--pairs");
  args.flag("--complete");
  args.flag("--canonical");
  args.option("--contacts-out");
  args.option("-o");
  declare_grasp_format(args);
  args.parse();
  args.expect_positionals(1, 2, "CONTACTS [GRASPS]");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const std::size_t arity = args.has("--pairs") ? 2 : 3;
  const bool canonical = args.has("--canonical");
  if (args.has("--complete") && args.positionals().size() == 2)
    throw UsageError("--complete proves every grasp of CONTACTS: give no GRASPS");
  const ReportFormat format = grasp_format(args, set, arity);
  std::vector<Grasp> grasps;
  if (args.positionals().size() == 2) {
    ReportReader reader(args.positionals()[1], set, format);
    while (reader.next()) grasps.emplace_back(reader.indices(), reader.indices() + arity);
  } else if (format.header || format.one_based || format.ids || !format.columns.empty()) {
    throw UsageError("--header, --columns, --one-based and --ids describe GRASPS, which is not given");
  }
  if (auto path = args.value("--contacts-out")) {
    AtomicFile f(*path);
    f.stream() << Prover::canonical_contacts(set);
    f.commit();
  }
  Prover prover(set);
  with_output(args, [&](std::ostream& os) {
    std::string buf;
    auto put = [&](const ProofLine& l) {
      buf += canonical ? Prover::canonical_line(l) : prover.json_line(l);
      buf += '\n';
      if (buf.size() > (1u << 16)) os << buf, buf.clear();
    };
    if (canonical) buf = prover.canonical_header(arity) + "\n";
    if (!grasps.empty() || args.positionals().size() == 2) {
      ProofLine line;
      for (const auto& g : grasps) {
        prover.prove(g, line);
        put(line);
      }
    } else if (args.has("--complete")) {
      prover.prove_complete(arity, put);
    } else {
      prover.prove_all(arity, put);
    }
    os << buf;
  });
  return 0;
}

}  // namespace exactgrasp::cli
