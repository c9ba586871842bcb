// The JSON contact-set reader (docs/formats.md "Contact set"; reader.cpp's banner says how numbers
// and positions are kept around nlohmann's SAX parser).
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/exact/json_tree.hpp"
#include "reader_detail.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include <nlohmann/json.hpp>

namespace exactgrasp {

namespace {
using reader_detail::has_bom;
using reader_detail::is_digit;
using reader_detail::orient_edges;
using reader_detail::plural;
using reader_detail::PositionCounter;
}  // namespace

// ---------------------------------------------------------------------------------------------
// JSON
// ---------------------------------------------------------------------------------------------
namespace {
std::size_t json_number_end(std::string_view s, std::size_t i);
std::size_t json_string_end(std::string_view s, std::size_t i);
}  // namespace

// A copy of `s` in which every complete number token outside strings reads "0" + spaces. Scanning
// stops at the first token the lexer will reject (nothing after it is parsed anyway).
std::string neutralize_json_numbers(std::string_view s, std::vector<std::string_view>* originals) {
  std::string out(s);
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '"') {
      i = json_string_end(s, i);
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      const std::size_t e = json_number_end(s, i);
      if (e == std::string_view::npos) break;
      if (originals) originals->push_back(s.substr(i, e - i));
      out[i] = '0';
      std::fill(out.begin() + static_cast<std::ptrdiff_t>(i + 1),
                out.begin() + static_cast<std::ptrdiff_t>(e), ' ');
      i = e;
    } else {
      ++i;
    }
  }
  return out;
}

namespace {

bool is_json_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_json_structural(char c) {
  return c == '{' || c == '}' || c == '[' || c == ']' || c == ',' || c == ':' || c == '"';
}

constexpr std::size_t npos = std::string_view::npos;

// End of the JSON number (RFC 8259 grammar, maximal munch as nlohmann's lexer) starting at s[i],
// or npos if the token is incomplete (the lexer will reject it).
std::size_t json_number_end(std::string_view s, std::size_t i) {
  const std::size_t n = s.size();
  if (i < n && s[i] == '-') ++i;
  if (i >= n || !is_digit(s[i])) return npos;
  if (s[i] == '0') {
    ++i;
  } else {
    while (i < n && is_digit(s[i])) ++i;
  }
  if (i < n && s[i] == '.') {
    ++i;
    if (i >= n || !is_digit(s[i])) return npos;
    while (i < n && is_digit(s[i])) ++i;
  }
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (i >= n || !is_digit(s[i])) return npos;
    while (i < n && is_digit(s[i])) ++i;
  }
  return i;
}

// End of the string token whose opening quote is s[i]: one past the closing quote, or s.size()+1
// if it is not terminated.
std::size_t json_string_end(std::string_view s, std::size_t i) {
  for (++i; i < s.size(); ++i) {
    if (s[i] == '\\') {
      ++i;
    } else if (s[i] == '"') {
      return i + 1;
    }
  }
  return s.size() + 1;
}

std::string neutralize_numbers(std::string_view s) { return neutralize_json_numbers(s, nullptr); }

// Containers opened while this many are open are kept without their contents (the schema's
// deepest container, an edge [x, y], is the fifth).
constexpr std::size_t kKeptDepth = 5;

std::string key_path(const std::string& parent, const std::string& key) {
  const bool plain = !key.empty() && key.size() <= 64 && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || is_digit(c) || c == '_';
  });
  if (plain) return parent.empty() ? key : parent + "." + key;
  std::string q = "[\"";
  for (char c : quote_excerpt(key, 64)) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return parent + q + "\"]";
}

std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

// Builds a JNode tree from SAX events, with the position of every token.
class Builder final : public nlohmann::json_sax<nlohmann::json> {
  static constexpr char kNumberStart = '\0';  // token(): a number starts with '-' or a digit

 public:
  Builder(std::string_view original, const std::string& name)
      : s_(original), name_(name), positions_(original), pos_(has_bom(original) ? 3 : 0) {}

  bool null() override { return scalar(JNode::Kind::Null, 'n'); }
  bool boolean(bool v) override {
    return v ? scalar(JNode::Kind::True, 't') : scalar(JNode::Kind::False, 'f');
  }
  bool number_integer(number_integer_t) override { return number(); }
  bool number_unsigned(number_unsigned_t) override { return number(); }
  bool number_float(number_float_t, const string_t&) override { return number(); }
  bool string(string_t& v) override {
    JNode node = token('"', JNode::Kind::String);
    node.text = std::move(v);
    add(std::move(node));
    return true;
  }
  bool binary(binary_t&) override { return true; }  // not produced by the JSON parser
  bool start_object(std::size_t) override { return open('{', JNode::Kind::Object); }
  bool end_object() override { return close('}'); }
  bool start_array(std::size_t) override { return open('[', JNode::Kind::Array); }
  bool end_array() override { return close(']'); }
  bool key(string_t& v) override {
    const JNode node = token('"', JNode::Kind::String);
    if (skip_ == 0) stack_.back().keys.push_back(JKey{std::move(v), node.line, node.column});
    return true;
  }

  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    // `position` counts the bytes the lexer consumed, the offending one included.
    const std::size_t offset = std::min(position > 0 ? position - 1 : 0, s_.size());
    const auto [line, column] = positions_.at(offending_token_start(offset));
    std::string what = ex.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 4: syntax error ..."
    if (const std::size_t colon = what.find(": "); colon != std::string::npos) {
      what = what.substr(colon + 2);
    }
    if (what.size() > 200) what = quote_excerpt(what, 200);
    throw InputError(Where{name_, line, column, current_path()}, "invalid JSON: " + what);
  }

  JNode take_root() { return std::move(root_); }

 private:
  JNode token(char first, JNode::Kind kind) {
    while (pos_ < s_.size() && (is_json_space(s_[pos_]) || s_[pos_] == ',' || s_[pos_] == ':')) {
      ++pos_;
    }
    const bool ok = pos_ < s_.size() && (first == kNumberStart
                                             ? s_[pos_] == '-' || is_digit(s_[pos_])
                                             : s_[pos_] == first);
    if (!ok) {
      throw std::logic_error("JSON reader: position tracking lost step with the parser");
    }
    JNode node;
    node.kind = kind;
    std::tie(node.line, node.column) = positions_.at(pos_);
    const std::size_t start = pos_;
    switch (kind) {
      case JNode::Kind::String:
        pos_ = std::min(json_string_end(s_, pos_), s_.size());
        break;
      case JNode::Kind::Number:
        pos_ = json_number_end(s_, pos_);
        if (pos_ == npos) throw std::logic_error("JSON reader: number token out of step");
        node.raw = s_.substr(start, pos_ - start);
        break;
      case JNode::Kind::True:
      case JNode::Kind::Null:
        pos_ += 4;
        break;
      case JNode::Kind::False:
        pos_ += 5;
        break;
      case JNode::Kind::Object:
      case JNode::Kind::Array:
        pos_ += 1;
        break;
    }
    return node;
  }

  bool scalar(JNode::Kind kind, char first) {
    add(token(first, kind));
    return true;
  }

  bool number() {
    add(token(kNumberStart, JNode::Kind::Number));
    return true;
  }

  bool open(char first, JNode::Kind kind) {
    JNode node = token(first, kind);
    if (skip_ > 0) {
      ++skip_;
    } else if (stack_.size() >= kKeptDepth) {
      node.truncated = true;
      add(std::move(node));
      skip_ = 1;
    } else {
      stack_.push_back(std::move(node));
    }
    return true;
  }

  bool close(char last) {
    (void)token(last, JNode::Kind::Object);
    if (skip_ > 0) {
      --skip_;
      return true;
    }
    JNode node = std::move(stack_.back());
    stack_.pop_back();
    add(std::move(node));
    return true;
  }

  void add(JNode node) {
    if (skip_ > 0) return;
    if (stack_.empty()) {
      root_ = std::move(node);
    } else {
      stack_.back().items.push_back(std::move(node));
    }
  }

  // The path of the value being parsed, from the open containers.
  std::string current_path() const {
    std::string path;
    for (std::size_t d = 0; d < stack_.size(); ++d) {
      const JNode& c = stack_[d];
      const bool innermost = d + 1 == stack_.size();
      if (c.kind == JNode::Kind::Object) {
        if (c.keys.empty()) break;
        path = key_path(path, c.keys.back().name);
      } else if (innermost && skip_ > 0) {  // inside a container deeper than the schema
        path = index_path(path, c.items.size() - 1) + "...";
      } else {
        path = index_path(path, c.items.size());
      }
    }
    return path;
  }

  // The start of the token containing byte `offset`, re-lexing from the cursor (the end of the
  // last token the parser accepted). A lexer error may be detected one byte after a bad word
  // ("tru}"): then the word is the offending token.
  std::size_t offending_token_start(std::size_t offset) const {
    std::size_t i = pos_;
    std::size_t prev_word_start = npos, prev_word_end = npos;
    while (i < s_.size()) {
      const char c = s_[i];
      if (is_json_space(c)) {
        ++i;
        continue;
      }
      std::size_t end;
      bool word = false;
      if (c == '"') {
        end = json_string_end(s_, i);
      } else if (is_json_structural(c)) {
        end = i + 1;
      } else {
        end = i;
        while (end < s_.size() && !is_json_space(s_[end]) && !is_json_structural(s_[end])) ++end;
        word = true;
      }
      if (offset < i) break;
      if (offset < end) {
        if (offset == i && prev_word_end == i) return prev_word_start;
        return i;
      }
      if (word) {
        prev_word_start = i;
        prev_word_end = end;
      } else {
        prev_word_end = npos;
      }
      i = end;
    }
    if (prev_word_end == offset) return prev_word_start;
    return std::max(offset, std::min(pos_, s_.size()));
  }

  std::string_view s_;
  const std::string& name_;
  PositionCounter positions_;
  std::size_t pos_;
  std::vector<JNode> stack_;
  std::size_t skip_ = 0;
  JNode root_;
};

// Checks the tree against the schema and builds the contacts.
class Validator {
 public:
  Validator(const std::string& name, const ReadOptions& options) : name_(name), options_(options) {}

  ContactSet run(const JNode& root) {
    ContactSet set;
    set.source = name_;
    if (root.kind != JNode::Kind::Object) {
      throw InputError(at(root, ""), "expected a JSON object {\"contacts\": [...]}, got " +
                                         describe(root));
    }
    bool seen = false;
    for (std::size_t m = 0; m < root.keys.size(); ++m) {
      const JKey& key = root.keys[m];
      const JNode& value = root.items[m];
      if (key.name != "contacts") {
        throw InputError(at(key, key_path("", key.name)),
                         "unknown key: the top-level object has only \"contacts\"");
      }
      if (seen) throw InputError(at(key, "contacts"), "duplicate key");
      seen = true;
      if (value.kind != JNode::Kind::Array) {
        throw InputError(at(value, "contacts"),
                         "expected an array of contacts, got " + describe(value));
      }
      if (value.items.size() > options_.max_contacts)
        check_contact_count(value.items.size(), options_, at(value.items[options_.max_contacts], index_path("contacts", options_.max_contacts)));
      set.contacts.reserve(value.items.size());
      for (std::size_t i = 0; i < value.items.size(); ++i) {
        set.contacts.push_back(contact(value.items[i], index_path("contacts", i)));
      }
    }
    if (!seen) {
      throw InputError(at(root, "contacts"),
                       "missing: the top-level object needs a \"contacts\" array");
    }
    return set;
  }

 private:
  enum Key : unsigned { kP = 1, kN = 2, kMu = 4, kEdges = 8, kId = 16 };

  Contact contact(const JNode& obj, const std::string& path) {
    if (obj.kind != JNode::Kind::Object) {
      throw InputError(at(obj, path), "expected a contact object {\"p\": ..., ...}, got " +
                                          describe(obj));
    }
    unsigned seen = 0;
    const JKey* mu_key = nullptr;
    Vec2 p, normal, left, right;
    Q mu;
    std::string id;
    for (std::size_t m = 0; m < obj.keys.size(); ++m) {
      const JKey& key = obj.keys[m];
      const JNode& value = obj.items[m];
      const std::string kpath = key_path(path, key.name);
      unsigned k = 0;
      if (key.name == "p") k = kP;
      else if (key.name == "n") k = kN;
      else if (key.name == "mu") k = kMu;
      else if (key.name == "edges") k = kEdges;
      else if (key.name == "id") k = kId;
      if (k == 0) {
        throw InputError(at(key, kpath),
                         "unknown key: a contact has \"p\" and either \"n\" with \"mu\" or "
                         "\"edges\", and optionally \"id\"");
      }
      if (seen & k) throw InputError(at(key, kpath), "duplicate key");
      if ((k == kEdges && (seen & (kN | kMu))) || ((k & (kN | kMu)) && (seen & kEdges))) {
        throw InputError(at(key, kpath),
                         "a contact has either \"n\" with \"mu\" or \"edges\", not both");
      }
      seen |= k;
      switch (k) {
        case kP:
          p = vec2(value, kpath, "a position [x, y]");
          break;
        case kN:
          normal = vec2(value, kpath, "a normal [nx, ny]");
          if (is_zero(normal)) throw InputError(at(value, kpath), "the normal is the zero vector");
          break;
        case kMu:
          mu_key = &key;
          mu = number(value, kpath);
          if (sgn(mu) < 0) {
            throw InputError(at(value, kpath),
                             "the friction coefficient mu must be >= 0, got " + to_text(mu));
          }
          break;
        case kEdges: {
          if (value.kind != JNode::Kind::Array || value.items.size() != 2) {
            throw InputError(at(value, kpath),
                             "expected the edges [[lx, ly], [rx, ry]]: an array of 2 directions, "
                             "got " + describe(value));
          }
          left = vec2(value.items[0], index_path(kpath, 0), "the left edge [lx, ly]");
          right = vec2(value.items[1], index_path(kpath, 1), "the right edge [rx, ry]");
          if (is_zero(left)) {
            throw InputError(at(value.items[0], index_path(kpath, 0)),
                             "the left edge is the zero vector");
          }
          if (is_zero(right)) {
            throw InputError(at(value.items[1], index_path(kpath, 1)),
                             "the right edge is the zero vector");
          }
          orient_edges(left, right);
          if (const auto problem = edge_problem(left, right)) {
            throw InputError(at(value, kpath), *problem);
          }
          break;
        }
        case kId:
          if (value.kind != JNode::Kind::String) {
            throw InputError(at(value, kpath), "expected a string, got " + describe(value));
          }
          id = value.text;
          break;
        default:
          break;
      }
    }
    if (!(seen & kP)) throw InputError(at(obj, key_path(path, "p")), "missing: a contact needs \"p\"");
    if ((seen & kMu) && !(seen & kN)) {
      throw InputError(at(*mu_key, key_path(path, "mu")),
                       "\"mu\" goes with a normal \"n\", which is missing");
    }
    if ((seen & kN) && !(seen & kMu)) {
      throw InputError(at(obj, key_path(path, "mu")),
                       "missing: a contact with a normal \"n\" needs \"mu\" (0 for no friction)");
    }
    if (!(seen & (kN | kEdges))) {
      throw InputError(at(obj, path),
                       "missing: a contact needs either \"n\" with \"mu\" or \"edges\"");
    }
    Contact c;
    if (seen & kN) {
      c = contact_from_normal(p, normal, mu);
    } else {
      c.p = p;
      c.left = left;
      c.right = right;
    }
    c.id = std::move(id);
    c.where = at(obj, path);
    return c;
  }

  Vec2 vec2(const JNode& node, const std::string& path, const char* what) {
    if (node.kind != JNode::Kind::Array || node.items.size() != 2) {
      throw InputError(at(node, path), std::string("expected ") + what +
                                           ": an array of 2 numbers, got " + describe(node));
    }
    return Vec2{number(node.items[0], index_path(path, 0)),
                number(node.items[1], index_path(path, 1))};
  }

  Q number(const JNode& node, const std::string& path) {
    if (node.kind == JNode::Kind::Number) return take_number(parse_rational(node.raw, at(node, path)), options_, at(node, path));
    if (node.kind == JNode::Kind::String) return take_number(parse_rational(node.text, at(node, path)), options_, at(node, path));
    throw InputError(at(node, path),
                     "expected a number: integer, decimal or fraction n/d (a JSON number or a "
                     "string), got " + describe(node));
  }

  static std::string describe(const JNode& node) { return describe_json(node); }

  Where at(const JNode& node, std::string field) const {
    return Where{name_, node.line, node.column, std::move(field)};
  }
  Where at(const JKey& key, std::string field) const {
    return Where{name_, key.line, key.column, std::move(field)};
  }

  const std::string& name_;
  const ReadOptions& options_;
};

}  // namespace

JNode parse_json_tree(std::string_view text, const std::string& name) {
  reject_nul_bytes(text, name);
  const std::string neutral = neutralize_numbers(text);
  Builder builder(text, name);
  nlohmann::json::sax_parse(neutral.data(), neutral.data() + neutral.size(), &builder,
                            nlohmann::json::input_format_t::json, /*strict=*/true,
                            /*ignore_comments=*/false);
  return builder.take_root();
}

std::string json_key_path(const std::string& parent, const std::string& key) { return key_path(parent, key); }
std::string json_index_path(const std::string& parent, std::size_t i) { return index_path(parent, i); }

std::string describe_json(const JNode& node) {
  switch (node.kind) {
    case JNode::Kind::Object:
      return "an object";
    case JNode::Kind::Array:
      if (node.truncated) return "an array";
      return "an array of " + plural(node.items.size(), "element", "elements");
    case JNode::Kind::String:
      return "the string \"" + quote_excerpt(node.text) + "\"";
    case JNode::Kind::Number:
      return "the number " + quote_excerpt(node.raw);
    case JNode::Kind::True:
      return "true";
    case JNode::Kind::False:
      return "false";
    case JNode::Kind::Null:
      return "null";
  }
  return "a value";
}


ContactSet read_contacts_json(std::string_view text, const std::string& name, const ReadOptions& options) {
  return Validator(name, options).run(parse_json_tree(text, name));
}

}  // namespace exactgrasp
