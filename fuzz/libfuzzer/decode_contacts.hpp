// The structured decoding the libFuzzer harnesses share: 7 bytes per contact, up to 8 contacts
// with small rational positions and small integer edges (equal positions, parallel edges, edges
// through other contacts and μ = 0 are common), optionally moved by 2^-40.
#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>

#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp::libfuzzer {

inline constexpr std::size_t kBytesPerContact = 7;

// The contact set of the first bytes; *used receives how many bytes it took.
inline ContactSet decode_contacts(const std::uint8_t* data, std::size_t size, std::size_t* used = nullptr) {
  ContactSet s;
  std::size_t c = 0;
  for (; c + kBytesPerContact <= size && s.size() < 8; c += kBytesPerContact) {
    const std::uint8_t* b = data + c;
    Q den(1 + (b[2] & 3));
    Contact k;
    k.p = {Q(b[0] % 9 - 4) / den, Q(b[1] % 9 - 4) / den};
    if (b[2] & 4) k.p.x += Q(mpz_class(1), mpz_class(1) << 40);  // near-degenerate
    k.left = {Q(b[3] % 7 - 3), Q(b[4] % 7 - 3)};
    k.right = {Q(b[5] % 7 - 3), Q(b[6] % 7 - 3)};
    if (b[2] & 8) k.right = k.left;  // frictionless
    if (edge_problem(k.left, k.right)) std::swap(k.left, k.right);
    if (edge_problem(k.left, k.right)) continue;
    s.contacts.push_back(k);
  }
  if (used) *used = c;
  return s;
}

}  // namespace exactgrasp::libfuzzer
