// Writing grasp lists fast, in the formats of docs/formats.md "Grasp list output formats":
//   text  canonical lines "i j k\n" (the default, the format every command reads),
//   bin   a 16-byte header ("EXGRASP1", u32 arity, u32 n; little-endian) then u32 indices,
//   npy   a NumPy .npy (version 1.0) array of shape (K, arity), dtype '<u4',
//   count no grasps, only their number.
// The sinks encode into TripleSink::bytes; indices are written plus `base` (0, or 1 for
// --one-based).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "exactgrasp/exact/triple_sink.hpp"

namespace exactgrasp {

enum class GraspFormat { kText, kBin, kNpy, kCount };

// "text", "bin", "npy" or "count"; false for anything else.
bool parse_grasp_format(std::string_view name, GraspFormat& out);

// The precomputed decimal text of every index 0 … n − 1 (plus base), 16 bytes each, so that a
// line is a few fixed-size copies.
class IndexDigits {
 public:
  IndexDigits(std::uint32_t n, std::uint32_t base);
  const char* text(std::uint32_t i) const { return &chars_[16 * std::size_t{i}]; }
  std::uint32_t size(std::uint32_t i) const { return static_cast<std::uint32_t>(chars_[16 * std::size_t{i} + 15]); }

 private:
  std::vector<char> chars_;
};

// A sink of the given format for triples over n contacts (count: counts only).
std::unique_ptr<BufferedSink> make_triple_sink(GraspFormat format, std::uint32_t n, std::uint32_t base);

// The bytes before the grasps: bin's 16-byte header, npy's header for `count` grasps (padded to a
// fixed size, so a file can be rewritten in place once the count is known), nothing for text.
std::string grasp_header(GraspFormat format, std::size_t arity, std::uint32_t n, std::uint64_t count);

// Pairs (or any fixed-arity grasps) in the given format, without header.
std::string encode_grasps(GraspFormat format, std::span<const std::array<std::uint32_t, 2>> grasps,
                          std::uint32_t base);

}  // namespace exactgrasp
