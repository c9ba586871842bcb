// exactgrasp certify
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
  args.parse();
  args.expect_positionals(1, 2, "CONTACTS [GRASPS]");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const std::size_t arity = args.has("--pairs") ? 2 : 3;
  const bool canonical = args.has("--canonical");
  if (args.has("--complete") && args.positionals().size() == 2)
    throw UsageError("--complete proves every grasp of CONTACTS: give no GRASPS");
  std::vector<Grasp> grasps;
  if (args.positionals().size() == 2)
    for (auto& g : load_grasps(args.positionals()[1], arity, set.size())) grasps.push_back(g.grasp);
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
