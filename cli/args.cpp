#include <unistd.h>

#include <charconv>
#include <algorithm>
#include <cstdlib>

#include "cli.hpp"

namespace exactgrasp::cli {

void Args::parse() {
  bool only_positionals = false;
  for (std::size_t k = 0; k < argv_.size(); ++k) {
    const std::string& a = argv_[k];
    if (only_positionals || a.size() < 2 || a[0] != '-') {
      positionals_.push_back(a);
      continue;
    }
    if (a == "--") {
      only_positionals = true;
      continue;
    }
    std::string name = a, val;
    bool inline_value = false;
    if (auto eq = a.find('='); eq != std::string::npos && a.rfind("--", 0) == 0) {
      name = a.substr(0, eq);
      val = a.substr(eq + 1);
      inline_value = true;
    }
    if (std::find(flags_.begin(), flags_.end(), name) != flags_.end()) {
      if (inline_value) throw UsageError(name + " takes no value");
      set_flags_.push_back(name);
    } else if (std::find(options_.begin(), options_.end(), name) != options_.end()) {
      if (!inline_value) {
        if (k + 1 >= argv_.size()) throw UsageError(name + " needs a value");
        val = argv_[++k];
      }
      values_.emplace_back(name, val);
    } else if (std::find(pair_options_.begin(), pair_options_.end(), name) != pair_options_.end()) {
      if (inline_value) throw UsageError(name + " takes two values: " + name + " X Y");
      if (k + 2 >= argv_.size()) throw UsageError(name + " needs two values: " + name + " X Y");
      values_.emplace_back(name, argv_[k + 1] + " " + argv_[k + 2]);
      k += 2;
    } else {
      throw UsageError("unknown option '" + a + "'");
    }
  }
}

bool Args::has(const std::string& name) const {
  return std::find(set_flags_.begin(), set_flags_.end(), name) != set_flags_.end();
}

std::optional<std::string> Args::value(const std::string& name) const {
  std::optional<std::string> v;
  for (const auto& [n, x] : values_)
    if (n == name) v = x;  // the last one wins, as usual
  return v;
}

void Args::expect_positionals(std::size_t min, std::size_t max, const std::string& what) const {
  if (positionals_.size() < min || positionals_.size() > max)
    throw UsageError("expected " + what + ", got " + std::to_string(positionals_.size()) +
                     " argument(s)");
}

std::uint64_t parse_size(const std::string& text, const std::string& option) {
  std::uint64_t unit = 1, v = 0;
  std::string digits = text;
  if (!digits.empty()) {
    const char u = digits.back();
    if (u == 'K' || u == 'k') unit = std::uint64_t{1} << 10;
    if (u == 'M' || u == 'm') unit = std::uint64_t{1} << 20;
    if (u == 'G' || u == 'g') unit = std::uint64_t{1} << 30;
    if (unit != 1) digits.pop_back();
  }
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || r.ec != std::errc() ||
      r.ptr != digits.data() + digits.size() || v == 0 || v > ~std::uint64_t{0} / unit)
    throw UsageError(option + " expects a positive size in bytes (e.g. 4096, 64M, 2G), got '" + text + "'");
  return v * unit;
}

MemoryLimit memory_limit(const Args& args) {
  MemoryLimit m;
  if (auto v = args.value("--max-memory")) {
    m.bytes = parse_size(*v, "--max-memory");
    m.from_option = true;
  } else {
    m.bytes = static_cast<std::uint64_t>(::sysconf(_SC_PHYS_PAGES)) * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
  }
  return m;
}

std::vector<std::string> Args::given() const {
  std::vector<std::string> g = set_flags_;
  for (const auto& [n, v] : values_) g.push_back(n);
  return g;
}

}  // namespace exactgrasp::cli
