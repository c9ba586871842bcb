// Input errors: everything the user can get wrong is reported with file, line, column and field.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>

namespace exactgrasp {

// Where in an input a value sits. line/column are 1-based; 0 means "not applicable".
struct Where {
  std::string file;   // path as given by the user, or a label such as "<demo>"
  std::size_t line = 0;
  std::size_t column = 0;
  std::string field;  // e.g. "contacts[2].mu" or "field 5 (mu)"
};

// Bad input or usage. The command line turns it into exit status 2.
class InputError : public std::runtime_error {
 public:
  InputError(Where where, const std::string& message);
  const Where& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  Where where_;
  std::string message_;
};

}  // namespace exactgrasp
