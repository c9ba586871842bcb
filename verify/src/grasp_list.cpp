#include "exactgrasp/verify/grasp_list.hpp"

#include <algorithm>
#include <numeric>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "exactgrasp/exact/reader.hpp"

namespace exactgrasp {
namespace {
std::string contact_range(std::size_t n) {
  if (n == 0) return "the contact set is empty";
  if (n == 1) return "the contact set has 1 contact (index 0)";
  return "the contact set has " + std::to_string(n) + " contacts (indices 0 to " +
         std::to_string(n - 1) + ")";
}
}  // namespace

GraspList read_grasp_list(std::string_view text, const std::string& name, std::size_t arity,
                          std::size_t contact_count) {
  if (arity == 0) throw std::invalid_argument("read_grasp_list: arity must be at least 1");
  const std::string shape = "a grasp line has " + std::to_string(arity) + " contact indices";
  // Indices at or above this are out of range (and cannot be stored in 32 bits either).
  const std::uint64_t limit = std::min<std::uint64_t>(contact_count, std::uint64_t{1} << 32);
  GraspList list;
  list.source = name;
  for_each_text_line(text, name, [&](const TextLine& tl) {
    const std::size_t k = tl.fields.size();
    std::vector<std::uint32_t> indices;
    indices.reserve(arity);
    for (std::size_t i = 0; i < k; ++i) {
      const TextField& f = tl.fields[i];
      const Where where{name, tl.line, f.column, "index " + std::to_string(i + 1)};
      if (f.text.empty()) {
        throw InputError(where,
                         "empty field (two commas in a row, or a comma at the start or end of the "
                         "line)");
      }
      if (i >= arity) {
        throw InputError(where, "unexpected field: " + shape + ", this one has " +
                                    (tl.more ? "more than " + std::to_string(kMaxFieldsPerLine) : std::to_string(k)));
      }
      std::uint64_t value = 0;
      bool big = false;
      for (char c : f.text) {
        if (c < '0' || c > '9') {
          throw InputError(where, "expected a contact index (a non-negative integer such as 0 or "
                                  "17), got '" + quote_excerpt(f.text) + "'");
        }
        if (!big) {  // value <= limit <= 2^32 here: no overflow
          value = value * 10 + static_cast<std::uint64_t>(c - '0');
          big = value >= limit;
        }
      }
      if (big) {
        throw InputError(where, "contact index " + quote_excerpt(f.text) + " is out of range: " +
                                    contact_range(contact_count));
      }
      const auto index = static_cast<std::uint32_t>(value);
      const auto prev = std::find(indices.begin(), indices.end(), index);
      if (prev != indices.end()) {
        throw InputError(where, "contact " + std::to_string(index) +
                                    " is repeated in this grasp (it is also index " +
                                    std::to_string(prev - indices.begin() + 1) + ")");
      }
      indices.push_back(index);
    }
    if (k < arity) {
      throw InputError(Where{name, tl.line, tl.end_column, "index " + std::to_string(k + 1)},
                       "missing index: " + shape + ", this one has " + std::to_string(k));
    }
    std::sort(indices.begin(), indices.end());
    list.grasps.push_back(GraspLine{std::move(indices), tl.line});
  });
  return list;
}

GraspList read_grasp_file(const std::string& path, std::size_t arity, std::size_t contact_count) {
  return read_grasp_list(read_file(path), path, arity, contact_count);
}

std::vector<DuplicateGrasp> find_duplicates(const GraspList& list) {
  std::vector<std::size_t> order(list.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return list.grasps[a].indices < list.grasps[b].indices;
  });
  std::vector<DuplicateGrasp> dups;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && list.grasps[order[j]].indices == list.grasps[order[i]].indices) {
      dups.push_back(DuplicateGrasp{list.grasps[order[j]].indices, list.grasps[order[i]].line,
                                    list.grasps[order[j]].line});
      ++j;
    }
    i = j;
  }
  std::sort(dups.begin(), dups.end(),
            [](const DuplicateGrasp& a, const DuplicateGrasp& b) { return a.line < b.line; });
  return dups;
}

bool grasp_less(std::span<const std::uint32_t> a, std::span<const std::uint32_t> b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
}

std::string format_grasp(std::span<const std::uint32_t> grasp) {
  std::vector<std::uint32_t> sorted(grasp.begin(), grasp.end());
  std::sort(sorted.begin(), sorted.end());
  std::string line;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (i) line += ' ';
    line += std::to_string(sorted[i]);
  }
  line += '\n';
  return line;
}

void write_grasp(std::ostream& out, std::span<const std::uint32_t> grasp) {
  out << format_grasp(grasp);
}

std::string format_grasps(const std::vector<std::vector<std::uint32_t>>& grasps) {
  std::vector<std::vector<std::uint32_t>> sorted = grasps;
  for (auto& g : sorted) std::sort(g.begin(), g.end());
  std::sort(sorted.begin(), sorted.end());
  std::string out;
  for (const auto& g : sorted) out += format_grasp(g);
  return out;
}

}  // namespace exactgrasp
