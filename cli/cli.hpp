// Shared pieces of the exactgrasp command: argument parsing, atomic output, command table.
#pragma once
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "exactgrasp/exact/output_file.hpp"

namespace exactgrasp::cli {

// Bad usage: exit status 2 with the message and a pointer to --help.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A subcommand's arguments: flags and options are declared up front; anything else that
// starts with '-' is a usage error; the rest are positionals.
class Args {
 public:
  Args(std::string command, std::vector<std::string> argv) : command_(std::move(command)), argv_(std::move(argv)) {}
  // Declare before parse(). `takes_value`: "--engine exact" or "--engine=exact".
  void flag(const std::string& name) { flags_.push_back(name); }
  void option(const std::string& name) { options_.push_back(name); }
  // An option with two values ("--center X Y"); value() returns them joined by one space.
  void option_pair(const std::string& name) { pair_options_.push_back(name); }
  void parse();

  bool has(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  // Exactly `count` positionals (names for the message), else UsageError.
  void expect_positionals(std::size_t min, std::size_t max, const std::string& what) const;
  const std::string& command() const { return command_; }
  // Every flag and option given on the command line (names as declared), in order.
  std::vector<std::string> given() const;

 private:
  std::string command_;
  std::vector<std::string> argv_;
  std::vector<std::string> flags_, options_, pair_options_;
  std::vector<std::string> set_flags_;
  std::vector<std::pair<std::string, std::string>> values_;
  std::vector<std::string> positionals_;
};

// A size in bytes for an option such as --max-input or --max-memory: digits with an optional K, M
// or G suffix (powers of 1024), positive and within 64 bits; else a UsageError naming `option`.
std::uint64_t parse_size(const std::string& text, const std::string& option);

// A non-negative integer option (digits only, at most 18), `dflt` when absent, at least `min`;
// else a UsageError naming it (cmd_fuzz.cpp; fuzz and suite).
std::uint64_t parse_count(const Args& args, const std::string& name, std::uint64_t dflt, std::uint64_t min = 0);
// Seconds for --seconds / --timeout: an exact number whose double lies in [0.001, 1e9]; else a
// UsageError naming `name` (cmd_fuzz.cpp; fuzz and suite).
double parse_seconds(const std::string& name, const std::string& text);

// The memory a command may plan for: --max-memory S if given (parse_size), else the machine's
// physical memory. `named()` says which, for messages.
struct MemoryLimit {
  std::uint64_t bytes = 0;
  bool from_option = false;
  const char* named() const { return from_option ? "--max-memory" : "physical memory"; }
};
MemoryLimit memory_limit(const Args& args);

// An output file that appears only complete, written safely (exact/output_file.hpp,
// docs/reliability.md): write through to devices and FIFOs, follow symbolic links, keep the mode.
using AtomicFile = exactgrasp::OutputFile;

struct Command {
  const char* name;
  const char* summary;
  const char* help;  // full --help text
  int (*run)(Args&);
};

const std::vector<Command>& commands();

// The subcommands (one file each).
// Spatial contact sets (cmd_spatial.cpp; docs/formats.md "Spatial contacts and grasps"): enumerate,
// verify, certify and check declare the spatial options, and after parsing hand a spatial CONTACTS
// to the spatial_ command (spatial_input: true if `path` is spatial; --fingers and --edges-count on
// a planar set are usage errors).
void declare_spatial_options(Args& args);
bool spatial_input(const Args& args, const std::string& path);
int spatial_enumerate(Args& args);
int spatial_verify(Args& args);
int spatial_certify(Args& args);
int spatial_check(Args& args);

int cmd_enumerate(Args&);
int cmd_certify(Args&);
int cmd_check(Args&);
int cmd_verify(Args&);
int cmd_demo(Args&);
int cmd_draw(Args&);
int cmd_explain(Args&);
int cmd_fuzz(Args&);
int cmd_suite(Args&);
int cmd_margin(Args&);
int cmd_quality(Args&);

}  // namespace exactgrasp::cli
