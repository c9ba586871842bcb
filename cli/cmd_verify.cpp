// exactgrasp verify
#include "io.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/verify.hpp"

namespace exactgrasp::cli {

int cmd_verify(Args& args) {
  args.flag("--pairs");
  args.parse();
  args.expect_positionals(2, 2, "CONTACTS GRASPS");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const std::size_t arity = args.has("--pairs") ? 2 : 3;
  const auto reported = load_grasps(args.positionals()[1], arity, set.size());
  const VerifyReport r = verify_grasps(set, reported, arity);
  auto& os = std::cout;
  os << "missing " << r.missing << " extra " << r.extra << " agree " << r.agree << "\n";
  for (const auto& d : r.differences) {
    os << (d.missing ? "missing" : "extra");
    for (auto c : d.grasp) os << ' ' << c;
    os << '\n';
    for (const auto& line : d.reasons) os << "  " << line << '\n';
  }
  for (const auto& d : r.duplicates) {
    os << "duplicate";
    for (auto c : d.grasp) os << ' ' << c;
    os << "\n  listed on lines";
    for (std::size_t k = 0; k < d.lines.size(); ++k) os << (k ? ", " : " ") << d.lines[k];
    os << '\n';
  }
  return r.missing || r.extra ? 1 : 0;
}

}  // namespace exactgrasp::cli
