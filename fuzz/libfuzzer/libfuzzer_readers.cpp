// libFuzzer harness for the readers: contact sets (JSON and plain text), grasp lists and numbers.
// Any input must either parse or raise an InputError (never crash, hang or trip a sanitizer); a
// contact set that parses must survive the canonical JSON round trip unchanged.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/fuzz/corpus.hpp"
#include "exactgrasp/verify/grasp_list.hpp"

using namespace exactgrasp;

namespace {

void round_trip(const ContactSet& s) {
  const ContactSet back = read_contacts(fuzz::canonical_json(s), "round-trip.json");
  bool same = back.size() == s.size();
  for (std::size_t k = 0; same && k < s.size(); ++k)
    same = back.contacts[k].p == s.contacts[k].p && back.contacts[k].left == s.contacts[k].left &&
           back.contacts[k].right == s.contacts[k].right;
  if (!same) {
    std::fprintf(stderr, "canonical JSON round trip changed the contact set:\n%s", fuzz::canonical_json(s).c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    round_trip(read_contacts(text, "input.json"));
  } catch (const InputError&) {
  }
  try {
    round_trip(read_contacts(text, "input.txt"));
  } catch (const InputError&) {
  }
  try {
    (void)read_grasp_list(text, "input.grasps", 3, 64);
  } catch (const InputError&) {
  }
  try {
    (void)read_grasp_list(text, "input.pairs", 2, 64);
  } catch (const InputError&) {
  }
  try {
    (void)parse_rational(text.substr(0, 256), Where{"input", 1, 1, "number"});
  } catch (const InputError&) {
  }
  return 0;
}
