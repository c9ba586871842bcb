// exactgrasp certify
#include <algorithm>
#include <charconv>
#include "grasp_options.hpp"
#include "io.hpp"
#include "quality_options.hpp"
#include "exactgrasp/exact/reader.hpp"
#include "exactgrasp/verify/certificate_io.hpp"
#include "exactgrasp/verify/prover.hpp"

namespace exactgrasp::cli {

namespace {

// The indices of a proof line's grasp or cover, from `first` on: each < n, strictly ascending
// after sorting a grasp (a cover must be ascending as written), else an error at the field.
std::vector<std::uint32_t> part_indices(const std::vector<std::string>& f, std::size_t first, std::size_t count,
                                        std::size_t n, bool sorted_as_written, const Where& at) {
  std::vector<std::uint32_t> out;
  for (std::size_t k = first; k < first + count; ++k) {
    Where w = at;
    w.field = "field " + std::to_string(k + 1);
    std::uint32_t v = 0;
    if (k >= f.size()) throw InputError(w, "the line ends before its contact indices do");
    const auto r = std::from_chars(f[k].data(), f[k].data() + f[k].size(), v);
    if (r.ec != std::errc() || r.ptr != f[k].data() + f[k].size() || v >= n)
      throw InputError(w, "expected a contact index below " + std::to_string(n));
    out.push_back(v);
  }
  if (!sorted_as_written) std::sort(out.begin(), out.end());
  for (std::size_t k = 1; k < out.size(); ++k)
    if (out[k] <= out[k - 1]) throw InputError(at, "contact indices must be distinct and ascending");
  return out;
}

// certify --merge: the parts of a sharded complete proof (certify --complete --shard K/N, all
// in one format: JSON lines or the canonical text form) joined into one complete proof.
int merge_parts(Args& args, const ContactSet& set, std::size_t arity) {
  const auto n = set.size();
  std::vector<ProofPartLine> lines;
  int canonical = -1;  // the parts' format, from the first part
  for (std::size_t p = 1; p < args.positionals().size(); ++p) {
    const std::string& path = args.positionals()[p];
    const std::string text = read_file(path);
    const bool is_canonical = text.rfind("p ", 0) == 0;
    if (canonical == -1) canonical = is_canonical;
    if (canonical != static_cast<int>(is_canonical))
      throw InputError(Where{path, 1, 1, ""}, std::string("this part is ") + (is_canonical ? "in the canonical text form" : "JSON lines") +
                                                  ", the first part is not: merge parts of one format");
    if (!is_canonical) {
      const auto certs = read_certificates(text, path, n);
      std::vector<std::string_view> raw;
      for (std::size_t s = 0; s <= text.size();) {
        const std::size_t e = std::min(text.find('\n', s), text.size());
        raw.push_back(std::string_view(text).substr(s, e - s));
        s = e + 1;
      }
      for (const auto& c : certs) {
        if (!c.cover && c.grasp.size() != arity)
          throw InputError(Where{path, c.line, 1, "grasp"}, "a grasp of " + std::to_string(c.grasp.size()) +
                                                                " contact(s); expected " + std::to_string(arity) +
                                                                (arity == 2 ? " (--pairs)" : " (triples; --pairs for pairs)"));
        ProofPartLine l;
        l.kind = c.fc ? ProofLine::fc : c.cover ? ProofLine::cover : ProofLine::not_fc;
        l.contacts.assign(c.grasp.begin(), c.grasp.end());
        std::sort(l.contacts.begin(), l.contacts.end());
        std::string_view t = raw[c.line - 1];
        if (!t.empty() && t.back() == '\r') t.remove_suffix(1);
        l.text = t;
        lines.push_back(std::move(l));
      }
      continue;
    }
    std::size_t line_no = 0;
    for (std::size_t s = 0; s < text.size();) {
      const std::size_t e = std::min(text.find('\n', s), text.size());
      const std::string line = text.substr(s, e - s);
      s = e + 1;
      ++line_no;
      std::vector<std::string> f;
      for (std::size_t a = 0; a < line.size();) {
        const std::size_t b = std::min(line.find(' ', a), line.size());
        f.push_back(line.substr(a, b - a));
        a = b + 1;
      }
      const Where at{path, line_no, 1, ""};
      if (line_no == 1) {
        const std::string want = "p " + std::to_string(arity) + " " + std::to_string(n);
        if (line != want)
          throw InputError(at, "the header is '" + quote_excerpt(line, 64) + "', expected '" + want + "' (" +
                                   (arity == 2 ? "pairs" : "triples") + " of CONTACTS)");
        continue;
      }
      ProofPartLine l;
      if (f.empty()) throw InputError(Where{path, line_no, 1, "field 1"}, "empty line");
      if (f[0] == "f") {
        l.kind = ProofLine::fc;
        l.contacts = part_indices(f, 1, arity, n, true, at);
      } else if (f[0] == "n") {
        l.kind = ProofLine::not_fc;
        l.contacts = part_indices(f, 4, arity, n, true, at);
      } else if (f[0] == "s" && f.size() >= 5) {
        l.kind = ProofLine::cover;
        const unsigned m = parse_count(f[4], "the cover's count", 0, static_cast<unsigned>(n));
        l.contacts = part_indices(f, 5, m, n, true, at);
      } else {
        throw InputError(Where{path, line_no, 1, "field 1"}, "expected a line of kind f, n or s");
      }
      l.text = line;
      lines.push_back(std::move(l));
    }
  }
  const auto merged = merge_complete_parts(static_cast<std::uint32_t>(n), arity, lines);
  with_output(args, [&](std::ostream& os) {
    std::string buf;
    if (canonical == 1) buf = "p " + std::to_string(arity) + " " + std::to_string(n) + "\n";
    for (const ProofPartLine* l : merged) {
      buf += l->text;
      buf += '\n';
      if (buf.size() > (1u << 16)) os << buf, buf.clear();
    }
    os << buf;
  });
  return 0;
}

// certify --quality: a quality certificate per grasp (docs/formats.md "Quality certificates"), the
// canonical text form only.
int certify_quality(Args& args, const ContactSet& set, std::size_t arity, const std::vector<Grasp>& grasps, bool given) {
  for (const char* o : {"--complete", "--canonical", "--shard", "--contacts-out"})
    if (args.has(o) || args.value(o)) throw UsageError(std::string("--quality writes quality certificates: no ") + o);
  if (args.value("--digits")) throw UsageError("--digits sets a decimal enclosure; a quality certificate is exact: no --digits");
  const QualityParams params = quality_options(args, "--quality");
  const auto certificate = [&](Grasp g) {
    std::sort(g.begin(), g.end());
    try {
      return quality_certificate_line(g, quality_certificate(set, g, params));
    } catch (const QualityNotRational& e) {
      throw InputError(Where{args.positionals()[0], 0, 0, e.contact < set.size() ? "contact " + std::to_string(e.contact) : ""},
                       e.what());
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--quality: ") + e.what());
    }
  };
  with_output(args, [&](std::ostream& os) {
    std::string buf = quality_certificate_header(arity, set.size(), params) + "\n";
    const auto put = [&](const Grasp& g) {
      buf += certificate(g);
      buf += '\n';
      if (buf.size() > (1u << 16)) os << buf, buf.clear();
    };
    if (given) {
      for (const auto& g : grasps) put(g);
    } else {
      const auto n = static_cast<std::uint32_t>(set.size());
      for (std::uint32_t i = 0; i < n; ++i)
        for (std::uint32_t j = i + 1; j < n; ++j) {
          if (arity == 2) put({i, j});
          else
            for (std::uint32_t k = j + 1; k < n; ++k) put({i, j, k});
        }
    }
    os << buf;
  });
  return 0;
}

}  // namespace

int cmd_certify(Args& args) {
  args.flag("--pairs");
  args.flag("--complete");
  args.flag("--canonical");
  args.flag("--merge");
  args.option("--contacts-out");
  args.option("--shard");
  args.option("-o");
  declare_grasp_format(args);
  declare_spatial_options(args);
  declare_quality_options(args, "--quality");
  args.parse();
  const bool quality = args.value("--quality").has_value();
  if (!quality && has_quality_options(args, "--quality"))
    throw UsageError("--center, --torque-scale, --torque-scaling and --normalise are quality parameters: add --quality L1|Linf");
  if (!args.positionals().empty() && spatial_input(args, args.positionals()[0])) {
    if (quality) throw UsageError("--quality: quality certificates are planar; the contact set is spatial");
    args.expect_positionals(1, 2, "CONTACTS [GRASPS]");
    return spatial_certify(args);
  }
  const std::size_t arity = args.has("--pairs") ? 2 : 3;
  if (args.has("--merge") && quality) throw UsageError("--merge joins proof parts: no --quality");
  if (args.has("--merge")) {
    args.expect_positionals(2, ~std::size_t{0}, "CONTACTS PART...");
    for (const char* o : {"--complete", "--canonical", "--shard", "--contacts-out", "--header", "--columns", "--one-based", "--ids"})
      if (args.has(o) || args.value(o)) throw UsageError(std::string("--merge takes the parts as they are: no ") + o);
    return merge_parts(args, read_contact_file(args.positionals()[0]), arity);
  }
  args.expect_positionals(1, 2, "CONTACTS [GRASPS]");
  const ContactSet set = read_contact_file(args.positionals()[0]);
  const bool canonical = args.has("--canonical");
  if (args.has("--complete") && args.positionals().size() == 2)
    throw UsageError("--complete proves every grasp of CONTACTS: give no GRASPS");
  if (args.value("--shard") && !args.has("--complete"))
    throw UsageError("--shard cuts a complete proof into parts: add --complete");
  const auto shard = shard_option(args);
  const ReportFormat format = grasp_format(args, set, arity);
  std::vector<Grasp> grasps;
  if (args.positionals().size() == 2) {
    ReportReader reader(args.positionals()[1], set, format);
    while (reader.next()) grasps.emplace_back(reader.indices(), reader.indices() + arity);
  } else if (format.header || format.one_based || format.ids || !format.columns.empty()) {
    throw UsageError("--header, --columns, --one-based and --ids describe GRASPS, which is not given");
  }
  if (quality) return certify_quality(args, set, arity, grasps, args.positionals().size() == 2);
  if (auto path = args.value("--contacts-out")) {
    AtomicFile f(*path);
    f.stream() << Prover::canonical_contacts(set);
    f.commit();
  }
  Prover prover(set);
  with_output(args, [&](std::ostream& os) {
    std::string buf;
    auto put = [&](const ProofLine& l) {
      buf += canonical ? Prover::canonical_line(l) : prover.json_line(l);
      buf += '\n';
      if (buf.size() > (1u << 16)) os << buf, buf.clear();
    };
    if (canonical) buf = prover.canonical_header(arity) + "\n";
    if (!grasps.empty() || args.positionals().size() == 2) {
      ProofLine line;
      for (const auto& g : grasps) {
        prover.prove(g, line);
        put(line);
      }
    } else if (args.has("--complete")) {
      if (shard)
        prover.prove_complete(arity, put, shard_anchors(static_cast<std::uint32_t>(set.size()), shard->first, shard->second));
      else
        prover.prove_complete(arity, put);
    } else {
      prover.prove_all(arity, put);
    }
    os << buf;
  });
  return 0;
}

}  // namespace exactgrasp::cli
