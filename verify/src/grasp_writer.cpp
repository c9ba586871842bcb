#include "exactgrasp/verify/grasp_writer.hpp"

#include <charconv>
#include <cstring>

namespace exactgrasp {

bool parse_grasp_format(std::string_view name, GraspFormat& out) {
  if (name == "text") out = GraspFormat::kText;
  else if (name == "bin") out = GraspFormat::kBin;
  else if (name == "npy") out = GraspFormat::kNpy;
  else if (name == "count") out = GraspFormat::kCount;
  else return false;
  return true;
}

IndexDigits::IndexDigits(std::uint32_t n, std::uint32_t base) : chars_(16 * std::size_t{n}, 0) {
  for (std::uint32_t i = 0; i < n; ++i) {
    char* p = &chars_[16 * std::size_t{i}];
    const auto r = std::to_chars(p, p + 15, std::uint64_t{i} + base);
    p[15] = static_cast<char>(r.ptr - p);
  }
}

namespace {

void put_u32(char* p, std::uint32_t v) {
  p[0] = static_cast<char>(v & 0xff);
  p[1] = static_cast<char>((v >> 8) & 0xff);
  p[2] = static_cast<char>((v >> 16) & 0xff);
  p[3] = static_cast<char>((v >> 24) & 0xff);
}

// Canonical text: the row prefix "i j " built once per row, then per k its digits and '\n',
// 64 lines at a time through a stack buffer.
class TextSink final : public BufferedSink {
 public:
  TextSink(std::shared_ptr<const IndexDigits> d) : d_(std::move(d)) {}
  std::unique_ptr<BufferedSink> fresh() const override { return std::make_unique<TextSink>(d_); }
  void triple(std::uint32_t i, std::uint32_t j, std::uint32_t k) override {
    prefix(i, j);
    char line[64];
    std::memcpy(line, pre_, 32);
    std::memcpy(line + plen_, d_->text(k), 16);
    const std::size_t len = plen_ + d_->size(k);
    line[len] = '\n';
    bytes.append(line, len + 1);
    ++triples;
  }
  void range(std::uint32_t i, std::uint32_t j, std::uint32_t k0, std::uint32_t k1) override {
    prefix(i, j);
    triples += k1 - k0;
    while (k0 < k1) {
      char* p = buf_;
      const std::uint32_t stop = k1 - k0 > 64 ? k0 + 64 : k1;
      for (std::uint32_t k = k0; k < stop; ++k) p = line(p, k);
      bytes.append(buf_, static_cast<std::size_t>(p - buf_));
      k0 = stop;
    }
  }
  void word(std::uint32_t i, std::uint32_t j, std::uint32_t base, std::uint64_t mask) override {
    prefix(i, j);
    char* p = buf_;
    for (; mask; mask &= mask - 1, ++triples) p = line(p, base + static_cast<std::uint32_t>(std::countr_zero(mask)));
    bytes.append(buf_, static_cast<std::size_t>(p - buf_));
  }

 private:
  void prefix(std::uint32_t i, std::uint32_t j) {
    if (i == pi_ && j == pj_) return;
    pi_ = i, pj_ = j;
    std::memcpy(pre_, d_->text(i), 16);
    std::size_t len = d_->size(i);
    pre_[len++] = ' ';
    std::memcpy(pre_ + len, d_->text(j), 16);
    len += d_->size(j);
    pre_[len++] = ' ';
    plen_ = len;
  }
  // Writes "<prefix><k>\n" at p: fixed-size copies (the buffers have the slack), then the length.
  char* line(char* p, std::uint32_t k) const {
    std::memcpy(p, pre_, 32);
    std::memcpy(p + plen_, d_->text(k), 16);
    p += plen_ + d_->size(k);
    *p++ = '\n';
    return p;
  }
  std::shared_ptr<const IndexDigits> d_;
  std::uint32_t pi_ = ~0u, pj_ = ~0u;
  char pre_[48] = {};
  std::size_t plen_ = 0;
  char buf_[64 * 48 + 64];  // 64 lines of at most 3 × 10 digits + 3 separators, and copy slack
};

// Little-endian u32 triples (bin and npy bodies).
class BinarySink final : public BufferedSink {
 public:
  explicit BinarySink(std::uint32_t base) : base_(base) {}
  std::unique_ptr<BufferedSink> fresh() const override { return std::make_unique<BinarySink>(base_); }
  void triple(std::uint32_t i, std::uint32_t j, std::uint32_t k) override {
    char rec[12];
    put_u32(rec, i + base_), put_u32(rec + 4, j + base_), put_u32(rec + 8, k + base_);
    bytes.append(rec, 12);
    ++triples;
  }
  void range(std::uint32_t i, std::uint32_t j, std::uint32_t k0, std::uint32_t k1) override {
    triples += k1 - k0;
    while (k0 < k1) {
      const std::uint32_t stop = k1 - k0 > 64 ? k0 + 64 : k1;
      char* p = buf_;
      for (std::uint32_t k = k0; k < stop; ++k, p += 12) put(p, i, j, k);
      bytes.append(buf_, static_cast<std::size_t>(p - buf_));
      k0 = stop;
    }
  }
  void word(std::uint32_t i, std::uint32_t j, std::uint32_t base, std::uint64_t mask) override {
    char* p = buf_;
    for (; mask; mask &= mask - 1, p += 12, ++triples) put(p, i, j, base + static_cast<std::uint32_t>(std::countr_zero(mask)));
    bytes.append(buf_, static_cast<std::size_t>(p - buf_));
  }

 private:
  void put(char* p, std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    put_u32(p, i + base_), put_u32(p + 4, j + base_), put_u32(p + 8, k + base_);
  }
  std::uint32_t base_;
  char buf_[64 * 12];
};

class CountSink final : public BufferedSink {
 public:
  std::unique_ptr<BufferedSink> fresh() const override { return std::make_unique<CountSink>(); }
  void triple(std::uint32_t, std::uint32_t, std::uint32_t) override { ++triples; }
  void range(std::uint32_t, std::uint32_t, std::uint32_t k0, std::uint32_t k1) override { triples += k1 - k0; }
  void word(std::uint32_t, std::uint32_t, std::uint32_t, std::uint64_t mask) override {
    triples += static_cast<std::uint64_t>(std::popcount(mask));
  }
};

}  // namespace

std::unique_ptr<BufferedSink> make_triple_sink(GraspFormat format, std::uint32_t n, std::uint32_t base) {
  switch (format) {
    case GraspFormat::kText: return std::make_unique<TextSink>(std::make_shared<const IndexDigits>(n, base));
    case GraspFormat::kBin:
    case GraspFormat::kNpy: return std::make_unique<BinarySink>(base);
    case GraspFormat::kCount: break;
  }
  return std::make_unique<CountSink>();
}

std::string grasp_header(GraspFormat format, std::size_t arity, std::uint32_t n, std::uint64_t count) {
  std::string h;
  if (format == GraspFormat::kBin) {
    h = "EXGRASP1";
    char w[8];
    put_u32(w, static_cast<std::uint32_t>(arity)), put_u32(w + 4, n);
    h.append(w, 8);
  } else if (format == GraspFormat::kNpy) {
    // Magic, version 1.0, header length (u16 LE), then a Python dict literal padded with spaces
    // and ended by '\n' so that the whole header is 128 bytes (room for a 20-digit count).
    std::string dict = "{'descr': '<u4', 'fortran_order': False, 'shape': (" + std::to_string(count) + ", " +
                       std::to_string(arity) + "), }";
    const std::size_t total = 128, len = total - 10;
    dict.resize(len - 1, ' ');
    dict.push_back('\n');
    h = std::string("\x93NUMPY\x01\x00", 8);
    h.push_back(static_cast<char>(len & 0xff));
    h.push_back(static_cast<char>(len >> 8));
    h += dict;
  }
  return h;
}

std::string encode_grasps(GraspFormat format, std::span<const std::array<std::uint32_t, 2>> grasps,
                          std::uint32_t base) {
  std::string out;
  if (format == GraspFormat::kCount) return out;
  for (const auto& g : grasps) {
    if (format == GraspFormat::kText) {
      out += std::to_string(std::uint64_t{g[0]} + base);
      out += ' ';
      out += std::to_string(std::uint64_t{g[1]} + base);
      out += '\n';
    } else {
      char rec[8];
      put_u32(rec, g[0] + base), put_u32(rec + 4, g[1] + base);
      out.append(rec, 8);
    }
  }
  return out;
}

}  // namespace exactgrasp
