// exactgrasp: exact enumeration and verification of planar force-closure grasps.
#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>

#include "cli.hpp"
#include "exactgrasp/exact/error.hpp"
#include "exactgrasp/exact/output_file.hpp"
#include "exactgrasp/exact/reader.hpp"

namespace {

void print_overview(std::ostream& os) {
  os << "usage: exactgrasp <command> [options] ...\n\n"
        "Exact-arithmetic reference and verifier for planar force-closure grasps.\n\n"
        "commands:\n";
  for (const auto& c : exactgrasp::cli::commands())
    os << "  " << c.name << std::string(12 - std::min<std::size_t>(11, std::string(c.name).size()), ' ')
       << c.summary << "\n";
  os << "\n'exactgrasp <command> --help' describes one command. Exit status: 0 success, 1 the\n"
        "answer is negative (differences found, a certificate failed), 2 bad input or usage, or\n"
        "an output that could not be written, 3 internal error (a bug: please report it with the\n"
        "input), 128+N ended by signal N (docs/reliability.md).\n\n"
        "Every command also takes --max-input BYTES (suffix K, M or G: powers of 1024): input\n"
        "files larger than this are refused (default 1G).\n";
}

// --max-input BYTES anywhere among the arguments (any command): taken out, applied.
void take_max_input(std::vector<std::string>& args) {
  for (std::size_t k = 0; k < args.size(); ++k) {
    std::string value;
    std::size_t used = 0;
    if (args[k] == "--") break;
    if (args[k] == "--max-input") {
      if (k + 1 >= args.size()) throw exactgrasp::cli::UsageError("--max-input needs a value");
      value = args[k + 1];
      used = 2;
    } else if (args[k].rfind("--max-input=", 0) == 0) {
      value = args[k].substr(12);
      used = 1;
    } else {
      continue;
    }
    exactgrasp::set_max_input_bytes(static_cast<std::size_t>(exactgrasp::cli::parse_size(value, "--max-input")));
    args.erase(args.begin() + static_cast<std::ptrdiff_t>(k), args.begin() + static_cast<std::ptrdiff_t>(k + used));
    --k;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace exactgrasp::cli;
  std::ios::sync_with_stdio(false);
  // Standard output through a buffer that keeps the reason of a failed write; EPIPE ends the
  // process as SIGPIPE (quietly, 141). Never freed: std::cout flushes it at exit.
  auto* out_buf = new exactgrasp::FdStreamBuf(1, "standard output", true);
  std::cout.rdbuf(out_buf);
  std::signal(SIGXFSZ, SIG_IGN);  // ulimit -f: EFBIG, reported, rather than a silent death
  exactgrasp::install_output_signal_cleanup();
  const std::string name = argc >= 2 ? argv[1] : "";
  // The status, unless standard output could not be written: then 2, with the reason.
  auto finish = [&](int status) {
    std::cout.flush();
    if (out_buf->error()) {
      std::cerr << "exactgrasp" << (name.empty() ? "" : " " + name)
                << ": cannot write standard output: " << std::strerror(out_buf->error()) << "\n";
      return 2;
    }
    return status;
  };
  if (argc < 2) {
    print_overview(std::cerr);
    return 2;
  }
  if (name == "--help" || name == "-h" || name == "help") {
    print_overview(std::cout);
    return finish(0);
  }
  if (name == "--version") {
    std::cout << "exactgrasp 0.1.0\n";
    return finish(0);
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
      return finish(0);
    }
  try {
    take_max_input(rest);
    Args args(name, rest);
    const int status = cmd->run(args);
    return finish(status);
  } catch (const exactgrasp::InputError& e) {
    const int status = finish(2);
    std::cerr << "exactgrasp " << name << ": " << e.what() << "\n";
    return status;
  } catch (const exactgrasp::OutputError& e) {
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
