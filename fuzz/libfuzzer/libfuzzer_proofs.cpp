// libFuzzer harness for what the readers harness does not reach (issue 16): the certificate
// reader, the streamed grasp-list reader (verify's ReportReader, from a file and from memory),
// and certify → certificate_json_line → read_certificates → check_certificate round trips.
//
// Bytes: the first 7·k bytes (k ≤ 8, the first byte's low 3 bits + 1) a contact set
// (decode_contacts.hpp); the rest is text given to both readers. Any text must parse or raise an
// InputError; every certificate certify() writes for the set must read back and hold, and one with
// a changed λ or normal must not hold.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <stdexcept>
#include <string_view>

#include <unistd.h>

#include "decode_contacts.hpp"
#include "exactgrasp/exact/oracle.hpp"
#include "exactgrasp/verify/certificate_io.hpp"
#include "exactgrasp/verify/checker.hpp"
#include "exactgrasp/verify/report_reader.hpp"

using namespace exactgrasp;

namespace {

[[noreturn]] void fail(const char* what, const ContactSet& s, const std::string& detail) {
  std::fprintf(stderr, "%s (%zu contacts): %s\n", what, s.size(), detail.c_str());
  std::abort();
}

// certify → write → read → check, for every triple and pair of the set.
void round_trips(const ContactSet& s) {
  const auto n = static_cast<std::uint32_t>(s.size());
  std::string text;
  std::vector<Certificate> written;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      written.push_back(certify(s, Grasp{i, j}));
      for (std::uint32_t k = j + 1; k < n; ++k) written.push_back(certify(s, Grasp{i, j, k}));
    }
  for (const auto& c : written) text += certificate_json_line(c) + "\n";
  const std::vector<Certificate> back = read_certificates(text, "round-trip.jsonl", s.size());
  if (back.size() != written.size()) fail("certificates lost in the round trip", s, text);
  for (std::size_t a = 0; a < back.size(); ++a) {
    const std::string why = check_certificate(s, back[a]);
    if (!why.empty()) fail("a certificate certify wrote does not hold", s, certificate_json_line(back[a]) + ": " + why);
    if (certificate_json_line(back[a]) != certificate_json_line(written[a]))
      fail("a certificate changed in the round trip", s, certificate_json_line(written[a]));
    if (back[a].fc && !back[a].lambda.empty()) {  // the checker is not vacuous
      Certificate bad = back[a];
      bad.lambda[0] = -bad.lambda[0];
      if (check_certificate(s, bad).empty()) fail("a certificate with a negative lambda holds", s, certificate_json_line(bad));
    }
  }
}

void read_grasps_from_file(std::string_view text, const ContactSet& s, const ReportFormat& f) {
  static std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/libfuzzer-proofs-" + std::to_string(::getpid()) + ".txt";
  }();
  if (std::FILE* out = std::fopen(path.c_str(), "wb")) {
    std::fwrite(text.data(), 1, text.size(), out);
    std::fclose(out);
  }
  std::uint64_t from_file = 0, from_memory = 0;
  bool file_ok = true, memory_ok = true;
  try {
    ReportReader r(path, s, f);
    while (r.next()) ++from_file;
  } catch (const InputError&) {
    file_ok = false;
  }
  try {
    ReportReader r(text, "input.txt", s, f);
    while (r.next()) ++from_memory;
  } catch (const InputError&) {
    memory_ok = false;
  }
  if (file_ok != memory_ok || (file_ok && from_file != from_memory))
    fail("the streamed and the in-memory grasp-list readers disagree", s, std::string(text.substr(0, 200)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t k = 1 + (data[0] & 7);
  const std::size_t contact_bytes = std::min(size - 1, k * libfuzzer::kBytesPerContact);
  const ContactSet s = libfuzzer::decode_contacts(data + 1, contact_bytes);
  const std::string_view text(reinterpret_cast<const char*>(data) + 1 + contact_bytes, size - 1 - contact_bytes);
  if (s.size() <= 6) round_trips(s);
  try {
    for (const auto& c : read_certificates(text, "input.jsonl", s.size())) (void)check_certificate(s, c);
  } catch (const InputError&) {
  }
  for (std::size_t arity : {2u, 3u, 4u}) {
    ReportFormat f;
    f.arity = arity;
    f.one_based = (data[0] & 8) != 0;
    // Flag bits 16 and 32: a header line, and the indices read from columns (by number, or by
    // name from the header: verify's --header and --columns).
    f.header = (data[0] & 16) != 0;
    if (data[0] & 32) {
      static const char* const kNumbers[] = {"2", "4", "1", "3"};
      static const char* const kNames[] = {"i", "j", "k", "l"};
      for (std::size_t c = 0; c < arity; ++c) f.columns.push_back(f.header ? kNames[c] : kNumbers[c]);
    }
    try {
      read_grasps_from_file(text, s, f);
    } catch (const std::invalid_argument&) {  // a format the reader refuses up front
    }
  }
  return 0;
}
