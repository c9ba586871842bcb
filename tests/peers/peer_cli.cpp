// suite_peer: the float peers of peers.hpp as an outside command, for `exactgrasp suite run
// --against` (docs/suite.md scorecards): prints the FC triples the peer finds, 0-based.
//   suite_peer hull|lp|det|naive-hull EPS CONTACTS
// Exit 2 on bad usage or input (the message on stderr).
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "exactgrasp/exact/reader.hpp"
#include "peers.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: suite_peer hull|lp|det|naive-hull EPS CONTACTS\n";
    return 2;
  }
  const std::string k = argv[1];
  const peers::Kind kind = k == "hull" ? peers::Kind::hull : k == "lp" ? peers::Kind::lp : k == "det" ? peers::Kind::det
                                                                                                       : peers::Kind::naive_hull;
  if (k != "hull" && k != "lp" && k != "det" && k != "naive-hull") {
    std::cerr << "suite_peer: unknown peer '" << k << "'\n";
    return 2;
  }
  try {
    const exactgrasp::ContactSet set = exactgrasp::read_contact_file(argv[3]);
    for (const auto& t : peers::fc_triples(set, kind, std::strtod(argv[2], nullptr)))
      std::printf("%u %u %u\n", t[0], t[1], t[2]);
  } catch (const std::exception& e) {
    std::cerr << "suite_peer: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
