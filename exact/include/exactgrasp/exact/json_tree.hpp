// The JSON tree the contact readers validate (planar and spatial): every token with its line and
// column, every number kept as its written text (docs/formats.md "Numbers"; reader.cpp's header
// comment says how). Shared so that the spatial reader has the same positions and messages.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace exactgrasp {

struct JKey {
  std::string name;
  std::size_t line = 0, column = 0;
};

struct JNode {
  enum class Kind : unsigned char { Object, Array, String, Number, True, False, Null };
  Kind kind = Kind::Null;
  bool truncated = false;  // a container deeper than the schema: its contents were not kept
  std::size_t line = 0, column = 0;
  std::string text;         // String: the decoded value
  std::string_view raw;     // Number: the written text (a view into the input)
  std::vector<JKey> keys;   // Object: keys[i] names items[i]
  std::vector<JNode> items;
};

// The tree of one JSON document (containers deeper than five levels are kept without their
// contents); an InputError at the faulty token for malformed JSON, a NUL byte or a duplicate key.
// Number nodes' `raw` views point into `text`, which must outlive the tree.
JNode parse_json_tree(std::string_view text, const std::string& name);

// Field paths as the readers write them: "contacts[2].mu", "contacts[0].edges[1][0]".
std::string json_key_path(const std::string& parent, const std::string& key);
std::string json_index_path(const std::string& parent, std::size_t i);
// "an array of 2 elements", "the string \"x\"", ... for messages.
std::string describe_json(const JNode& node);

}  // namespace exactgrasp
