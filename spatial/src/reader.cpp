#include "exactgrasp/spatial/reader.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <optional>

#include "exactgrasp/exact/json_tree.hpp"
#include "exactgrasp/spatial/force_closure.hpp"

namespace exactgrasp::spatial {

namespace {

constexpr std::array<const char*, 7> kColumns = {"x", "y", "z", "nx", "ny", "nz", "mu"};
constexpr const char* kShape = "a spatial contact line has 7 fields (x y z nx ny nz mu)";

std::string_view unquote(std::string_view f) {
  return f.size() >= 2 && f.front() == '"' && f.back() == '"' ? f.substr(1, f.size() - 2) : f;
}

bool is_column_name(std::string_view f) {
  // Planar and spatial header names alike: a header is read as a header whichever it is.
  static constexpr std::array<const char*, 13> kAll = {"x",  "y",  "z",  "nx", "ny", "nz", "mu",
                                                       "lx", "ly", "rx", "ry", "id", "edges_count"};
  return std::find(kAll.begin(), kAll.end(), f) != kAll.end() || f == "gamma";
}

struct StopScan {};  // ends for_each_text_line after the first line

// An edge count from a number: an integer in [kMinEdges, kMaxEdges].
int edge_count(const Q& q, const Where& where) {
  if (q.get_den() != 1 || q < kMinEdges || q > kMaxEdges)
    throw InputError(where, "the pyramid's edge count must be an integer from " + std::to_string(kMinEdges) +
                                " to " + std::to_string(kMaxEdges) + ", got " + to_text(q));
  return static_cast<int>(q.get_num().get_si());
}

// The contact from a normal and mu (>= 0, checked by the caller), m edges.
SpatialContact from_normal(const Vec3& p, const Vec3& n, const Q& mu, int m, const Q& gamma) {
  SpatialContact c;
  c.p = p;
  c.normal = n;
  c.edges = pyramid_edges(n, mu, m);
  c.gamma = gamma;
  return c;
}

void check_ids(const SpatialSet& set) {
  check_unique_ids(
      set.size(), [&](std::size_t k) -> const std::string& { return set.contacts[k].id; },
      [&](std::size_t k) -> const Where& { return set.contacts[k].where; });
}

// ---- plain text ----

SpatialSet read_text(std::string_view text, const std::string& name, const SpatialReadOptions& options) {
  SpatialSet set;
  set.source = name;
  std::vector<std::string> header;
  std::array<std::size_t, 7> order{};
  std::size_t id_at = SIZE_MAX, edges_at = SIZE_MAX, gamma_at = SIZE_MAX;
  bool first = true;
  const auto header_line = [&](const TextLine& tl) {
    for (const auto& f : tl.fields) header.emplace_back(unquote(f.text));
    const auto find = [&](std::string_view n) {
      std::size_t at = SIZE_MAX;
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == n) {
          if (at != SIZE_MAX)
            throw InputError(Where{name, tl.line, tl.fields[i].column, "header"},
                             "the column '" + std::string(n) + "' is named twice");
          at = i;
        }
      return at;
    };
    for (std::size_t i = 0; i < kColumns.size(); ++i) {
      order[i] = find(kColumns[i]);
      if (order[i] == SIZE_MAX)
        throw InputError(Where{name, tl.line, tl.fields[0].column, "header"},
                         std::string("no column named '") + kColumns[i] +
                             "': a spatial header names the columns x, y, z, nx, ny, nz, mu (and optionally "
                             "id, edges_count, gamma), in any order");
    }
    id_at = find("id");
    edges_at = find("edges_count");
    gamma_at = find("gamma");
    for (std::size_t i = 0; i < header.size(); ++i)
      if (std::find(order.begin(), order.end(), i) == order.end() && i != id_at && i != edges_at && i != gamma_at)
        throw InputError(Where{name, tl.line, tl.fields[i].column, "header"},
                         "unknown column '" + quote_excerpt(header[i]) +
                             "' (the spatial columns are x, y, z, nx, ny, nz, mu and optionally id, edges_count, gamma)");
  };
  for_each_text_line(text, name, [&](const TextLine& line) {
    if (first) {
      first = false;
      if (!line.fields.empty() && is_column_name(unquote(line.fields[0].text))) {
        header_line(line);
        return;
      }
    }
    const std::size_t k = line.fields.size();
    const std::size_t want = header.empty() ? kColumns.size() : header.size();
    const auto label = [&](std::size_t i) {  // i: the field's 0-based position on the line
      std::string s = "field " + std::to_string(i + 1);
      if (!header.empty() && i < header.size()) return s + " (" + header[i] + ")";
      if (header.empty() && i < kColumns.size()) return s + " (" + kColumns[i] + ")";
      return s;
    };
    const auto at = [&](std::size_t i) { return Where{name, line.line, line.fields[i].column, label(i)}; };
    for (std::size_t i = 0; i < k && i < want; ++i)
      if (line.fields[i].text.empty())
        throw InputError(at(i), "empty field (two commas in a row, or a comma at the start or end of the line); " +
                                    std::string(kShape));
    if (k != want) {
      const std::string shape = header.empty() ? std::string(kShape) + " (the first contact line has 7 fields: the set is spatial)"
                                               : "the header names " + std::to_string(want) + " columns";
      if (k > want)
        throw InputError(at(want), "unexpected field: " + shape + ", this one has " +
                                       (line.more ? "more than " + std::to_string(kMaxFieldsPerLine) : std::to_string(k)));
      throw InputError(Where{name, line.line, line.end_column, "field " + std::to_string(k + 1)},
                       "missing field: " + shape + ", this one has " + std::to_string(k) +
                           (k == 1 ? " field" : " fields"));
    }
    const auto pos = [&](std::size_t canonical) { return header.empty() ? canonical : order[canonical]; };
    std::array<Q, 7> v;
    for (std::size_t i = 0; i < 7; ++i)
      v[i] = take_number(parse_rational(line.fields[pos(i)].text, at(pos(i))), options.base, at(pos(i)));
    const Vec3 p{v[0], v[1], v[2]}, n{v[3], v[4], v[5]};
    if (is_zero(n)) throw InputError(at(pos(3)), "the normal (nx, ny, nz) is the zero vector");
    if (sgn(v[6]) < 0) throw InputError(at(pos(6)), "the friction coefficient mu must be >= 0, got " + to_text(v[6]));
    int m = options.edges_count;
    if (edges_at != SIZE_MAX) m = edge_count(parse_rational(line.fields[edges_at].text, at(edges_at)), at(edges_at));
    Q gamma = 0;
    if (gamma_at != SIZE_MAX) {
      gamma = take_number(parse_rational(line.fields[gamma_at].text, at(gamma_at)), options.base, at(gamma_at));
      if (sgn(gamma) < 0)
        throw InputError(at(gamma_at), "the torsional friction coefficient gamma must be >= 0, got " + to_text(gamma));
    }
    SpatialContact c = from_normal(p, n, v[6], m, gamma);
    c.where = Where{name, line.line, line.fields[0].column, ""};
    check_contact_count(set.contacts.size(), options.base, c.where);
    if (id_at != SIZE_MAX) c.id = std::string(unquote(line.fields[id_at].text));
    set.contacts.push_back(std::move(c));
  });
  return set;
}

// ---- JSON ----

class Validator {
 public:
  Validator(const std::string& name, const SpatialReadOptions& options) : name_(name), options_(options) {}

  SpatialSet run(const JNode& root) {
    SpatialSet set;
    set.source = name_;
    if (root.kind != JNode::Kind::Object)
      throw InputError(at(root, ""), "expected a JSON object {\"contacts\": [...]}, got " + describe_json(root));
    bool seen = false;
    for (std::size_t m = 0; m < root.keys.size(); ++m) {
      const JKey& key = root.keys[m];
      const JNode& value = root.items[m];
      if (key.name != "contacts")
        throw InputError(at(key, json_key_path("", key.name)), "unknown key: the top-level object has only \"contacts\"");
      if (seen) throw InputError(at(key, "contacts"), "duplicate key");
      seen = true;
      if (value.kind != JNode::Kind::Array)
        throw InputError(at(value, "contacts"), "expected an array of contacts, got " + describe_json(value));
      for (std::size_t i = 0; i < value.items.size(); ++i) {
        const std::string path = json_index_path("contacts", i);
        check_contact_count(set.contacts.size(), options_.base, at(value.items[i], path));
        set.contacts.push_back(contact(value.items[i], path));
      }
    }
    if (!seen) throw InputError(at(root, "contacts"), "missing: the top-level object needs a \"contacts\" array");
    return set;
  }

 private:
  enum Key : unsigned { kP = 1, kN = 2, kMu = 4, kEdges = 8, kId = 16, kCount = 32, kFrictionless = 64, kGamma = 128 };

  SpatialContact contact(const JNode& obj, const std::string& path) {
    if (obj.kind != JNode::Kind::Object)
      throw InputError(at(obj, path), "expected a contact object {\"p\": ..., ...}, got " + describe_json(obj));
    unsigned seen = 0;
    Vec3 p, n{};
    Q mu, gamma = 0;
    int m = options_.edges_count;
    bool frictionless = false;
    std::vector<Vec3> edges;
    const JNode* edges_node = nullptr;
    std::string id;
    std::array<const JKey*, 8> keys{};
    for (std::size_t i = 0; i < obj.keys.size(); ++i) {
      const JKey& key = obj.keys[i];
      const JNode& value = obj.items[i];
      const std::string kpath = json_key_path(path, key.name);
      static constexpr std::array<const char*, 8> kNames = {"p",  "n",           "mu",           "edges",
                                                            "id", "edges_count", "frictionless", "gamma"};
      std::size_t which = 0;
      while (which < kNames.size() && key.name != kNames[which]) ++which;
      if (which == kNames.size())
        throw InputError(at(key, kpath),
                         "unknown key: a spatial contact has \"p\" and either \"n\" with \"mu\" (and optionally "
                         "\"edges_count\"), \"n\" with \"frictionless\": true, or \"edges\" (and optionally \"n\"); "
                         "optionally \"gamma\" and \"id\"");
      const unsigned k = 1u << which;
      if (seen & k) throw InputError(at(key, kpath), "duplicate key");
      seen |= k;
      keys[which] = &key;
      switch (k) {
        case kP: p = vec3(value, kpath, "a position [x, y, z]"); break;
        case kN:
          n = vec3(value, kpath, "a normal [nx, ny, nz]");
          if (is_zero(n)) throw InputError(at(value, kpath), "the normal is the zero vector");
          break;
        case kMu:
          mu = number(value, kpath);
          if (sgn(mu) < 0) throw InputError(at(value, kpath), "the friction coefficient mu must be >= 0, got " + to_text(mu));
          break;
        case kGamma:
          gamma = number(value, kpath);
          if (sgn(gamma) < 0)
            throw InputError(at(value, kpath), "the torsional friction coefficient gamma must be >= 0, got " + to_text(gamma));
          break;
        case kCount:
          if (value.kind != JNode::Kind::Number && value.kind != JNode::Kind::String)
            throw InputError(at(value, kpath), "expected an integer edge count, got " + describe_json(value));
          m = edge_count(number(value, kpath), at(value, kpath));
          break;
        case kFrictionless:
          if (value.kind != JNode::Kind::True && value.kind != JNode::Kind::False)
            throw InputError(at(value, kpath), "expected true or false, got " + describe_json(value));
          frictionless = value.kind == JNode::Kind::True;
          break;
        case kEdges:
          if (value.kind != JNode::Kind::Array || value.items.empty())
            throw InputError(at(value, kpath), "expected the edges [[ex, ey, ez], ...]: an array of 1 or more directions, got " +
                                                   describe_json(value));
          edges_node = &value;
          for (std::size_t e = 0; e < value.items.size(); ++e) {
            const std::string epath = json_index_path(kpath, e);
            edges.push_back(vec3(value.items[e], epath, "an edge direction [ex, ey, ez]"));
            if (is_zero(edges.back())) throw InputError(at(value.items[e], epath), "the edge is the zero vector");
          }
          break;
        case kId:
          if (value.kind != JNode::Kind::String)
            throw InputError(at(value, kpath), "expected a string, got " + describe_json(value));
          id = value.text;
          break;
        default: break;
      }
    }
    const auto conflict = [&](unsigned a, unsigned b, const char* why) {
      if ((seen & a) && (seen & b)) {
        const JKey* later = keys[static_cast<std::size_t>(__builtin_ctz(a))];
        const JKey* other = keys[static_cast<std::size_t>(__builtin_ctz(b))];
        if (other->line > later->line || (other->line == later->line && other->column > later->column)) later = other;
        throw InputError(at(*later, json_key_path(path, later->name)), why);
      }
    };
    conflict(kEdges, kMu, "a spatial contact has either \"n\" with \"mu\" or \"edges\", not both");
    conflict(kEdges, kCount, "\"edges_count\" goes with \"mu\" (the pyramid built from n and mu), not with \"edges\"");
    conflict(kEdges, kFrictionless, "\"frictionless\" goes with \"n\", not with \"edges\"");
    if (frictionless) conflict(kFrictionless, kMu, "a frictionless contact has no \"mu\" (or give \"mu\": 0)");
    if (!(seen & kP)) throw InputError(at(obj, json_key_path(path, "p")), "missing: a contact needs \"p\"");
    if ((seen & kCount) && !(seen & kMu))
      throw InputError(at(*keys[5], json_key_path(path, "edges_count")), "\"edges_count\" goes with \"n\" and \"mu\"");
    if ((seen & kMu) && !(seen & kN))
      throw InputError(at(*keys[2], json_key_path(path, "mu")), "\"mu\" goes with a normal \"n\", which is missing");
    if ((seen & kFrictionless) && !(seen & kN))
      throw InputError(at(*keys[6], json_key_path(path, "frictionless")), "\"frictionless\" goes with a normal \"n\", which is missing");
    if ((seen & kN) && !(seen & (kMu | kEdges)) && !frictionless)
      throw InputError(at(obj, json_key_path(path, "mu")),
                       "missing: a contact with a normal \"n\" needs \"mu\" (0 for no friction), \"frictionless\": true or \"edges\"");
    if (!(seen & (kN | kEdges)))
      throw InputError(at(obj, path), "missing: a contact needs either \"n\" with \"mu\" or \"edges\"");
    if (sgn(gamma) > 0 && !(seen & kN))
      throw InputError(at(*keys[7], json_key_path(path, "gamma")),
                       "a soft finger (\"gamma\" > 0) needs the normal \"n\" its torsion is about");
    SpatialContact c;
    if (seen & kEdges) {
      const std::string epath = json_key_path(path, "edges");
      if (seen & kN)
        for (std::size_t e = 0; e < edges.size(); ++e)
          if (sgn(dot(edges[e], n)) <= 0)
            throw InputError(at(edges_node->items[e], json_index_path(epath, e)),
                             "the edge points out of the object or along its surface: e.n <= 0 for the normal n");
      if (!cone_is_pointed(edges))
        throw InputError(at(*edges_node, epath),
                         "the edges span a cone that contains a line (some nonnegative combination of them is 0): "
                         "a friction cone is pointed");
      c.p = p;
      c.edges = std::move(edges);
      c.normal = n;
      c.gamma = gamma;
    } else {
      c = from_normal(p, n, frictionless ? Q(0) : mu, m, gamma);
    }
    c.id = std::move(id);
    c.where = at(obj, path);
    return c;
  }

  Vec3 vec3(const JNode& node, const std::string& path, const char* what) {
    if (node.kind != JNode::Kind::Array || node.items.size() != 3)
      throw InputError(at(node, path), std::string("expected ") + what + ": an array of 3 numbers (the set is spatial: "
                                           "contacts[0].p has 3 components), got " + describe_json(node));
    return Vec3{number(node.items[0], json_index_path(path, 0)), number(node.items[1], json_index_path(path, 1)),
                number(node.items[2], json_index_path(path, 2))};
  }

  Q number(const JNode& node, const std::string& path) {
    if (node.kind == JNode::Kind::Number) return take_number(parse_rational(node.raw, at(node, path)), options_.base, at(node, path));
    if (node.kind == JNode::Kind::String) return take_number(parse_rational(node.text, at(node, path)), options_.base, at(node, path));
    throw InputError(at(node, path), "expected a number: integer, decimal or fraction n/d (a JSON number or a string), got " +
                                         describe_json(node));
  }

  Where at(const JNode& node, std::string field) const { return Where{name_, node.line, node.column, std::move(field)}; }
  Where at(const JKey& key, std::string field) const { return Where{name_, key.line, key.column, std::move(field)}; }

  const std::string& name_;
  const SpatialReadOptions& options_;
};

}  // namespace

namespace {

// A forward scan of JSON text far enough to see the first contact's "p" (nothing is converted or
// kept): 3 or 2, or nullopt when the text ends first (a prefix of a file). Malformed JSON is 2: the
// planar reader reports it.
class JsonScan {
 public:
  explicit JsonScan(std::string_view s) : s_(s) {
    if (s_.size() >= 3 && s_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;
  }

  std::optional<int> run() {
    if (!open('{')) return result();
    while (true) {
      std::string key;
      if (!string(&key) || !punct(':')) return result();
      if (key == "contacts") return contacts();
      if (!value() || !next_member('}')) return result();
    }
  }

 private:
  std::optional<int> contacts() {
    if (!open('[') || !open('{')) return result();
    while (true) {
      std::string key;
      if (!string(&key) || !punct(':')) return result();
      if (key == "p") {
        if (!open('[')) return result();
        int count = 0;
        ws();
        if (i_ < s_.size() && s_[i_] == ']') return 2;
        while (true) {
          if (!value()) return result();
          ++count;
          ws();
          if (i_ >= s_.size()) return std::nullopt;
          if (s_[i_] == ']') return count == 3 ? 3 : 2;
          if (s_[i_++] != ',') return 2;
        }
      }
      if (!value() || !next_member('}')) return result();
    }
  }
  // After a failed step: nullopt if the text ran out, else 2 (malformed, or the shape says planar).
  std::optional<int> result() const { return !ended_ && i_ >= s_.size() ? std::nullopt : std::optional<int>(2); }
  void ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
  }
  bool punct(char c) {
    ws();
    if (i_ >= s_.size() || s_[i_] != c) return false;
    ++i_;
    return true;
  }
  bool open(char c) { return punct(c); }
  // "," then another member (true), or the closing `c` / anything else (false).
  bool next_member(char c) {
    ws();
    if (i_ < s_.size() && s_[i_] == ',') {
      ++i_;
      return true;
    }
    if (i_ < s_.size() && s_[i_] == c) ended_ = true;  // the object ended: no such key
    return false;
  }
  bool string(std::string* out) {
    ws();
    if (i_ >= s_.size() || s_[i_] != '"') return false;
    for (++i_; i_ < s_.size(); ++i_) {
      if (s_[i_] == '\\') {
        if (++i_ < s_.size() && out) *out += s_[i_];
        continue;
      }
      if (s_[i_] == '"') {
        ++i_;
        return true;
      }
      if (out) *out += s_[i_];
    }
    return false;
  }
  bool value() {
    ws();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    if (c == '"') return string(nullptr);
    if (c == '{' || c == '[') {
      int depth = 0;
      while (i_ < s_.size()) {
        const char d = s_[i_];
        if (d == '"') {
          if (!string(nullptr)) return false;
          continue;
        }
        if (d == '{' || d == '[') ++depth;
        if (d == '}' || d == ']') --depth;
        ++i_;
        if (depth == 0) return true;
      }
      return false;
    }
    const std::size_t start = i_;
    while (i_ < s_.size() && s_[i_] != ',' && s_[i_] != ']' && s_[i_] != '}' && s_[i_] != ' ' && s_[i_] != '\n' &&
           s_[i_] != '\t' && s_[i_] != '\r')
      ++i_;
    return i_ > start && i_ < s_.size();
  }

  std::string_view s_;
  std::size_t i_ = 0;
  bool ended_ = false;
};

// The dimension if `text` (the whole file, or a prefix of it when !whole) shows it.
std::optional<int> dimension_of(std::string_view text, const std::string& name, bool whole) {
  if (is_json_name(name)) {
    const auto d = JsonScan(text).run();
    if (d || !whole) return d;
    return 2;
  }
  if (!whole) {  // only complete lines of a prefix
    const auto nl = text.rfind('\n');
    text = nl == std::string_view::npos ? std::string_view() : text.substr(0, nl + 1);
  }
  std::optional<int> dim;
  try {
    for_each_text_line(text, name, [&](const TextLine& line) {
      dim = 2;
      if (!line.fields.empty() && is_column_name(unquote(line.fields[0].text))) {
        for (const auto& f : line.fields)
          if (unquote(f.text) == "z") dim = 3;
      } else if (line.fields.size() == 7) {
        dim = 3;
      }
      throw StopScan{};
    });
  } catch (const StopScan&) {
  } catch (const InputError&) {
    return 2;  // the planar reader reports it
  }
  if (!dim && whole) return 2;
  return dim;
}

}  // namespace

int contact_set_dimension(std::string_view text, const std::string& name) { return *dimension_of(text, name, true); }

int contact_file_dimension(const std::string& path) {
  // A prefix first (a large planar set is not read twice); the whole file only if it does not tell.
  // Only regular files: a pipe or a device is read once, by the planar reader (docs/formats.md).
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return 2;
  std::ifstream in(path, std::ios::binary);
  if (in) {
    std::string prefix(std::size_t{1} << 20, '\0');
    in.read(prefix.data(), static_cast<std::streamsize>(prefix.size()));
    prefix.resize(static_cast<std::size_t>(in.gcount()));
    const bool whole = in.eof();
    if (const auto d = dimension_of(prefix, path, whole)) return *d;
  }
  return contact_set_dimension(read_file(path), path);
}

SpatialSet read_spatial_contacts(std::string_view text, const std::string& name, const SpatialReadOptions& options) {
  edge_count(Q(options.edges_count), Where{name, 0, 0, "edges_count"});  // the default's range, for callers in code
  SpatialSet set = is_json_name(name) ? Validator(name, options).run(parse_json_tree(text, name))
                                      : read_text(text, name, options);
  check_ids(set);
  return set;
}

SpatialSet read_spatial_contact_file(const std::string& path, const SpatialReadOptions& options) {
  return read_spatial_contacts(read_file(path), path, options);
}

}  // namespace exactgrasp::spatial
