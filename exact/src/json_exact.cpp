#include "exactgrasp/exact/json_exact.hpp"

#include "exactgrasp/exact/reader.hpp"

namespace exactgrasp {

std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t offset) {
  std::size_t line = 1, col = 1;
  for (std::size_t k = 0; k < offset && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

namespace {

using json = nlohmann::json;

// nlohmann's DOM builder, except that floats keep their text and duplicate keys are refused.
struct ExactDom {
  ExactDom(json& root, const std::vector<std::string_view>& numbers) : dom(root, true), numbers_(numbers) {}
  nlohmann::detail::json_sax_dom_parser<json> dom;
  std::vector<std::vector<std::string>> keys;  // keys seen per open object
  std::string duplicate;

  bool null() { return dom.null(); }
  bool boolean(bool b) { return dom.boolean(b); }
  // Numbers were neutralised to "0" before parsing; each event takes the next written text.
  // Plain integers that fit 64 bits stay integers; everything else becomes its text, a string.
  bool number() {
    const std::string_view t = next < numbers_.size() ? numbers_[next++] : std::string_view("0");
    const bool plain = !t.empty() && t.size() <= 18 &&
                       t.find_first_not_of("0123456789", t[0] == '-' ? 1 : 0) == std::string_view::npos &&
                       t != "-";
    if (plain) return dom.number_integer(std::stoll(std::string(t)));
    json::string_t copy(t);
    return dom.string(copy);
  }
  bool number_integer(json::number_integer_t) { return number(); }
  bool number_unsigned(json::number_unsigned_t) { return number(); }
  bool number_float(json::number_float_t, const json::string_t&) { return number(); }
  bool string(json::string_t& s) { return dom.string(s); }
  bool binary(json::binary_t& b) { return dom.binary(b); }
  bool start_object(std::size_t n) {
    keys.emplace_back();
    return dom.start_object(n);
  }
  bool key(json::string_t& k) {
    for (const auto& seen : keys.back())
      if (seen == k) {
        duplicate = k;
        return false;
      }
    keys.back().push_back(k);
    return dom.key(k);
  }
  bool end_object() {
    keys.pop_back();
    return dom.end_object();
  }
  bool start_array(std::size_t n) { return dom.start_array(n); }
  bool end_array() { return dom.end_array(); }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception& e) {
    error_pos = pos;
    error_text = e.what();
    return false;
  }
  std::size_t error_pos = 0;
  std::string error_text;
  const std::vector<std::string_view>& numbers_;
  std::size_t next = 0;
};

// Position counting input: nlohmann reads through this iterator, so we know how far it got.
struct CountingIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* p;
  std::size_t* consumed;
  reference operator*() const { return *p; }
  CountingIterator& operator++() {
    ++p;
    ++*consumed;
    return *this;
  }
  bool operator==(const CountingIterator& o) const { return p == o.p; }
  bool operator!=(const CountingIterator& o) const { return p != o.p; }
};

}  // namespace

json parse_json_exact(std::string_view text, const Where& where) {
  json root;
  std::vector<std::string_view> numbers;
  const std::string masked = neutralize_json_numbers(text, &numbers);
  ExactDom sax(root, numbers);
  std::size_t consumed = 0;
  CountingIterator first{masked.data(), &consumed}, last{masked.data() + masked.size(), &consumed};
  const bool ok = json::sax_parse(first, last, &sax, json::input_format_t::json, true);
  if (ok) return root;
  Where w = where;
  if (!sax.duplicate.empty()) {
    // The duplicate key has just been read: report where its text starts.
    const std::string quoted = "\"" + sax.duplicate + "\"";
    std::size_t at = text.rfind(quoted, consumed);
    auto [l, c] = line_column(text, at == std::string_view::npos ? consumed : at);
    w.line = where.line ? where.line + l - 1 : l;
    w.column = c;
    throw InputError(w, "duplicate key '" + quote_excerpt(sax.duplicate, 64) + "'");
  }
  const std::size_t pos = sax.error_pos ? sax.error_pos - 1 : 0;
  auto [l, c] = line_column(text, pos);
  w.line = where.line ? where.line + l - 1 : l;
  w.column = c;
  std::string msg = sax.error_text;
  // nlohmann's text starts with "[json.exception.parse_error.101] parse error at line 1, column 5: "
  if (auto k = msg.find(": "); k != std::string::npos && msg.rfind("[json.exception", 0) == 0)
    msg = msg.substr(k + 2);
  throw InputError(w, "invalid JSON: " + quote_excerpt(msg, 200));  // its "last read: '...'" quotes the input
}

Q json_rational(const nlohmann::json& v, const Where& where) {
  if (v.is_string()) return parse_rational(v.get_ref<const std::string&>(), where);
  if (v.is_number_unsigned()) return Q(mpz_class(std::to_string(v.get<std::uint64_t>())));
  if (v.is_number_integer()) return Q(mpz_class(std::to_string(v.get<std::int64_t>())));
  throw InputError(where, std::string("expected a number (or a string holding one), got ") +
                              v.type_name());
}

}  // namespace exactgrasp
