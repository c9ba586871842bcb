#include "exactgrasp/exact/error.hpp"

namespace exactgrasp {
namespace {
std::string describe(const Where& w, const std::string& message) {
  std::string s = w.file.empty() ? std::string("<input>") : w.file;
  if (w.line) {
    s += ":" + std::to_string(w.line);
    if (w.column) s += ":" + std::to_string(w.column);
  }
  s += ": ";
  if (!w.field.empty()) s += w.field + ": ";
  return s + message;
}
}  // namespace

InputError::InputError(Where where, const std::string& message)
    : std::runtime_error(describe(where, message)), where_(std::move(where)), message_(message) {}

}  // namespace exactgrasp
