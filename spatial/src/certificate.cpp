#include "exactgrasp/spatial/certificate.hpp"

namespace exactgrasp::spatial {

std::string canonical_contacts(const SpatialSet& set) {
  std::string s;
  for (const auto& c : set.contacts) {
    for (const auto& x : c.p) s += to_text(x) + " ";
    for (const auto& x : c.normal) s += to_text(x) + " ";
    s += to_text(c.gamma) + " " + std::to_string(c.edges.size());
    for (const auto& e : c.edges)
      for (const auto& x : e) s += " " + to_text(x);
    s += "\n";
  }
  return s;
}

std::string canonical_header(std::size_t arity, std::size_t n) {
  return "p6 " + std::to_string(arity) + " " + std::to_string(n);
}

std::string canonical_line(std::span<const std::uint32_t> grasp, const Decision<6>& d) {
  std::string s;
  if (d.fc) {
    s = "f";
    for (auto g : grasp) s += " " + std::to_string(g);
    for (auto b : d.basis) s += " " + std::to_string(b);
    for (const auto& l : d.lambda) s += " " + l.get_str();
    return s;
  }
  s = "n";
  for (const auto& v : d.normal) s += " " + v.get_str();
  for (auto g : grasp) s += " " + std::to_string(g);
  return s;
}

std::string json_line(std::span<const std::uint32_t> grasp, const Decision<6>& d) {
  std::string s = "{\"grasp\": [";
  for (std::size_t k = 0; k < grasp.size(); ++k) s += (k ? ", " : "") + std::to_string(grasp[k]);
  s += "], \"fc\": ";
  const auto list = [&](const auto& xs, bool quoted) {
    std::string out = "[";
    bool first = true;
    for (const auto& x : xs) {
      out += first ? "" : ", ";
      first = false;
      if constexpr (std::is_same_v<std::decay_t<decltype(x)>, mpz_class>) out += "\"" + x.get_str() + "\"";
      else out += quoted ? "\"" + std::to_string(x) + "\"" : std::to_string(x);
    }
    return out + "]";
  };
  if (d.fc) return s + "true, \"basis\": " + list(d.basis, false) + ", \"lambda\": " + list(d.lambda, true) + "}";
  return s + "false, \"normal\": " + list(d.normal, true) + "}";
}

}  // namespace exactgrasp::spatial
