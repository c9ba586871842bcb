#include "exactgrasp/verify/certificate_io.hpp"

#include "exactgrasp/exact/json_exact.hpp"
#include "exactgrasp/exact/reader.hpp"

namespace exactgrasp {

using json = nlohmann::json;

std::string certificate_json_line(const Certificate& cert) {
  json j;
  j[cert.cover ? "contacts" : "grasp"] = cert.grasp;
  j["fc"] = cert.fc;
  if (cert.fc) {
    j["basis"] = cert.basis;
    json l = json::array();
    for (const auto& q : cert.lambda) l.push_back(q.get_str());
    j["lambda"] = l;
  } else {
    j["normal"] = {cert.normal.x.get_str(), cert.normal.y.get_str(), cert.normal.t.get_str()};
  }
  return j.dump();
}

namespace {

// The column where `"key"` starts in the line, for messages (1 if not found).
std::size_t key_column(std::string_view line, const std::string& key) {
  const auto at = line.find("\"" + key + "\"");
  return at == std::string_view::npos ? 1 : at + 1;
}

std::uint32_t index_value(const json& v, std::size_t limit, const Where& w, const char* what) {
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
    throw InputError(w, std::string("expected a nonnegative integer ") + what);
  const auto k = v.get<std::uint64_t>();
  if (k >= limit)
    throw InputError(w, std::string(what) + " " + std::to_string(k) + " is out of range (0.." +
                            std::to_string(limit - 1) + ")");
  return static_cast<std::uint32_t>(k);
}

}  // namespace

std::vector<Certificate> read_certificates(std::string_view text, const std::string& name,
                                           std::size_t n_contacts) {
  std::vector<Certificate> out;
  std::size_t line_no = 0, start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    ++line_no;
    start = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) {
      if (end == text.size()) break;
      continue;
    }
    Where at{name, line_no, 1, ""};
    // The JSON parser skips a byte order mark at the start of any text it parses; the file's
    // format allows one only at the start of the file (docs/formats.md).
    if (line_no > 1 && line.size() >= 3 && line.substr(0, 3) == "\xEF\xBB\xBF")
      throw InputError(at, "a byte order mark is allowed only at the start of the file");
    const json j = parse_json_exact(line, at);
    if (!j.is_object()) throw InputError(at, "expected a JSON object per line");
    // The key names the field; an unknown one is quoted as the contact reader quotes JSON keys.
    auto field = [&](const std::string& key) {
      return Where{name, line_no, key_column(line, key), quote_excerpt(key, 64)};
    };
    for (const auto& [key, value] : j.items())
      if (key != "grasp" && key != "fc" && key != "basis" && key != "lambda" && key != "normal" &&
          key != "contacts")
        throw InputError(field(key), "unknown key");
    Certificate c;
    c.line = line_no;
    c.cover = j.contains("contacts");
    const std::string list = c.cover ? "contacts" : "grasp";
    if (c.cover && j.contains("grasp"))
      throw InputError(field("contacts"), "a certificate has either \"grasp\" or \"contacts\", not both");
    if (!j.contains(list) || !j[list].is_array() || j[list].empty())
      throw InputError(field(list), "expected a nonempty array of contact indices");
    for (const auto& v : j[list]) c.grasp.push_back(index_value(v, n_contacts, field(list), "contact index"));
    if (c.cover) {
      for (std::size_t a = 1; a < c.grasp.size(); ++a)
        if (c.grasp[a] <= c.grasp[a - 1])
          throw InputError(field(list), "a cover's contacts must be strictly ascending");
    } else {
      for (std::size_t a = 0; a < c.grasp.size(); ++a)
        for (std::size_t b = a + 1; b < c.grasp.size(); ++b)
          if (c.grasp[a] == c.grasp[b])
            throw InputError(field(list), "contact index " + std::to_string(c.grasp[a]) + " is repeated");
    }
    if (!j.contains("fc") || !j["fc"].is_boolean()) throw InputError(field("fc"), "expected true or false");
    c.fc = j["fc"].get<bool>();
    if (c.cover && c.fc) throw InputError(field("fc"), "a cover (\"contacts\") proves not FC: expected false");
    const std::size_t m = 2 * c.grasp.size();
    if (c.fc) {
      if (j.contains("normal")) throw InputError(field("normal"), "an fc: true certificate has no normal");
      if (!j.contains("basis") || !j["basis"].is_array() || j["basis"].size() != 3)
        throw InputError(field("basis"), "expected three wrench positions");
      for (std::size_t k = 0; k < 3; ++k) c.basis[k] = index_value(j["basis"][k], m, field("basis"), "wrench position");
      if (!j.contains("lambda") || !j["lambda"].is_array() || j["lambda"].size() != m)
        throw InputError(field("lambda"), "expected " + std::to_string(m) + " rationals, one per boundary wrench");
      for (std::size_t k = 0; k < m; ++k) {
        Where w = field("lambda");
        w.field = "lambda[" + std::to_string(k) + "]";
        c.lambda.push_back(json_rational(j["lambda"][k], w));
      }
    } else {
      if (j.contains("lambda") || j.contains("basis"))
        throw InputError(field(j.contains("lambda") ? "lambda" : "basis"), "an fc: false certificate has no lambda or basis");
      if (!j.contains("normal") || !j["normal"].is_array() || j["normal"].size() != 3)
        throw InputError(field("normal"), "expected three rationals");
      Q v[3];
      for (std::size_t k = 0; k < 3; ++k) {
        Where w = field("normal");
        w.field = "normal[" + std::to_string(k) + "]";
        v[k] = json_rational(j["normal"][k], w);
      }
      c.normal = {v[0], v[1], v[2]};
    }
    out.push_back(std::move(c));
    if (end == text.size()) break;
  }
  return out;
}

}  // namespace exactgrasp
