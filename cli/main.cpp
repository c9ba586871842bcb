// exactgrasp: exact enumeration and verification of planar force-closure grasps.
#include <exception>
#include <iostream>
#include <new>

#include "cli.hpp"
#include "exactgrasp/exact/error.hpp"

namespace {

void print_overview(std::ostream& os) {
  os << "usage: exactgrasp <command> [options] ...\n\n"
        "Exact-arithmetic reference and verifier for planar force-closure grasps.\n\n"
        "commands:\n";
  for (const auto& c : exactgrasp::cli::commands())
    os << "  " << c.name << std::string(12 - std::min<std::size_t>(11, std::string(c.name).size()), ' ')
       << c.summary << "\n";
  os << "\n'exactgrasp <command> --help' describes one command. Exit status: 0 success, 1 the\n"
        "answer is negative (differences found, a certificate failed), 2 bad input or usage,\n"
        "3 internal error (a bug: please report it with the input).\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace exactgrasp::cli;
  std::ios::sync_with_stdio(false);
  if (argc < 2) {
    print_overview(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_overview(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << "exactgrasp 0.1.0\n";
    return 0;
  }
  const Command* cmd = nullptr;
  for (const auto& c : commands())
    if (name == c.name) cmd = &c;
  if (!cmd) {
    std::cerr << "exactgrasp: unknown command '" << name << "'\n\n";
    print_overview(std::cerr);
    return 2;
  }
  std::vector<std::string> rest(argv + 2, argv + argc);
  for (const auto& a : rest)
    if (a == "--help" || a == "-h") {
      std::cout << cmd->help;
      return 0;
    }
  try {
    Args args(name, rest);
    const int status = cmd->run(args);
    std::cout.flush();
    if (!std::cout) {
      std::cerr << "exactgrasp " << name << ": error writing standard output\n";
      return 2;
    }
    return status;
  } catch (const exactgrasp::InputError& e) {
    std::cout.flush();
    std::cerr << "exactgrasp " << name << ": " << e.what() << "\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "exactgrasp " << name << ": " << e.what() << "\n(see 'exactgrasp " << name
              << " --help')\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "exactgrasp " << name << ": out of memory\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "exactgrasp " << name << ": internal error: " << e.what() << "\n";
    return 3;
  }
}
