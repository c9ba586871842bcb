// exactgrasp check
#include "io.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/certificate_io.hpp"
#include "exactgrasp/verify/checker.hpp"

namespace exactgrasp::cli {

int cmd_check(Args& args) {
  args.parse();
  args.expect_positionals(2, 2, "CONTACTS CERTIFICATES");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const std::string& path = args.positionals()[1];
  const auto certs = read_certificates(read_file(path), path, set.size());
  std::size_t fails = 0;
  std::string report;
  for (std::size_t k = 0; k < certs.size(); ++k) {
    const std::string why = check_certificate(set, certs[k]);
    if (why.empty()) continue;
    ++fails;
    std::string g;
    for (auto c : certs[k].grasp) g += " " + std::to_string(c);
    report += "fails" + g + ": " + why + "\n";
  }
  std::cout << "certificates " << certs.size() << " hold " << certs.size() - fails << " fail " << fails
            << "\n"
            << report;
  return fails ? 1 : 0;
}

}  // namespace exactgrasp::cli
