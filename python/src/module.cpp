// exactgrasp._core: the pybind11 bindings of the public API (exactgrasp/exactgrasp.hpp). The
// Python package (python/exactgrasp/__init__.py) turns user input into exact text and wraps the
// results; docs/python.md. Input errors become exactgrasp.InputError, a ValueError whose message is
// the command line's.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sys/mman.h>

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <string_view>
#include <memory>
#include <new>
#include <optional>

#include "exactgrasp/exact/exact_engine.hpp"
#include "exactgrasp/exact/quality.hpp"
#include "exactgrasp/verify/quality_certificates.hpp"
#include "exactgrasp/exactgrasp.hpp"
#include "exactgrasp/fast/engines.hpp"
#include "exactgrasp/verify/certificate_io.hpp"
#include "exactgrasp/verify/grasp_list.hpp"
#include "exactgrasp/verify/grasp_writer.hpp"
#include "exactgrasp/spatial/certificate.hpp"
#include "exactgrasp/spatial/enumerate.hpp"
#include "exactgrasp/spatial/reader.hpp"

namespace py = pybind11;
using namespace exactgrasp;

namespace {

// An exact rational as a fractions.Fraction (no double on the way). The integers cross in hex:
// Python limits decimal text <-> int conversions (int_max_str_digits, 4300 digits by default),
// not power-of-two bases, and the readers accept 100,000 digits.
py::object to_fraction(const Q& q) {
  static py::object fraction = py::module_::import("fractions").attr("Fraction");
  const auto as_int = [](const mpz_class& z) {
    PyObject* o = PyLong_FromString(z.get_str(16).c_str(), nullptr, 16);
    if (!o) throw py::error_already_set();
    return py::reinterpret_steal<py::object>(o);
  };
  return fraction(as_int(q.get_num()), as_int(q.get_den()));
}

py::tuple wrench_fractions(const Wrench& w) { return py::make_tuple(to_fraction(w.x), to_fraction(w.y), to_fraction(w.t)); }

py::list fraction_list(const std::vector<Q>& v) {
  py::list l;
  for (const auto& q : v) l.append(to_fraction(q));
  return l;
}

// A grasp from Python ints; a negative index is reported like an out-of-range one.
Grasp grasp_of(const ContactSet& set, const std::vector<long long>& indices, const Where& where) {
  Grasp g;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (indices[k] < 0 || indices[k] > std::numeric_limits<std::uint32_t>::max())
      throw InputError(Where{where.file, where.line, 0, "index " + std::to_string(k + 1)},
                       "contact index " + std::to_string(indices[k]) + " is out of range (the set has " +
                           std::to_string(set.size()) + " contacts)");
    g.push_back(static_cast<std::uint32_t>(indices[k]));
  }
  return checked_grasp(set, std::move(g), where);
}

const Where kPython{"<python>", 0, 0, ""};

// A growable array of int32 that numpy takes over without a copy. It reserves address space for
// the largest possible output at once (MAP_NORESERVE: no memory until written; the pages written
// are the only ones used) backed by transparent huge pages (madvise), so writing a gigabyte of
// triples costs a few hundred page faults and never a copy or a move. Where the reservation is
// refused (strict overcommit), it grows by mremap instead (pages move, bytes are not copied).
struct IndexBuffer {
  struct Mapping {
    void* p = nullptr;
    std::size_t bytes = 0;
    ~Mapping() {
      if (p) munmap(p, bytes);
    }
  };
  std::unique_ptr<Mapping> map = std::make_unique<Mapping>();
  std::int32_t* data = nullptr;
  std::size_t size = 0, capacity = 0;  // in int32s
  IndexBuffer(std::size_t initial, std::size_t most) {
    const std::size_t bytes = most * sizeof(std::int32_t);
    void* p = bytes >= (std::size_t{4} << 20) && bytes < (std::size_t{1} << 46)
                  ? mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0)
                  : MAP_FAILED;
    if (p == MAP_FAILED) {
      grow(initial);
      return;
    }
    madvise(p, bytes, MADV_HUGEPAGE);  // a hint; failure is harmless
    map->p = p;
    map->bytes = bytes;
    data = static_cast<std::int32_t*>(p);
    capacity = most;
  }
  void grow(std::size_t want) {
    const std::size_t bytes = want * sizeof(std::int32_t);
    void* p = map->p ? mremap(map->p, map->bytes, bytes, MREMAP_MAYMOVE)
                     : mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    map->p = p;
    map->bytes = bytes;
    if (bytes >= (std::size_t{4} << 20)) madvise(p, bytes, MADV_HUGEPAGE);  // a hint; failure is harmless
    data = static_cast<std::int32_t*>(p);
    capacity = want;
  }
  // Room for `more` int32s at data + size.
  std::int32_t* reserve(std::size_t more) {
    if (size + more > capacity) grow(std::max(capacity * 2, size + more));
    return data + size;
  }
  void push3(std::uint32_t i, std::uint32_t j, std::uint32_t k) {
    std::int32_t* p = reserve(3);
    p[0] = static_cast<std::int32_t>(i);
    p[1] = static_cast<std::int32_t>(j);
    p[2] = static_cast<std::int32_t>(k);
    size += 3;
  }
  // Bytes of native int32s (whole triples) appended.
  void append(std::string_view bytes) {
    const std::size_t ints = bytes.size() / sizeof(std::int32_t);
    std::memcpy(reserve(ints), bytes.data(), bytes.size());
    size += ints;
  }
  // A (size/width, width) numpy array owning the mapping.
  py::array_t<std::int32_t> release(std::size_t width) {
    std::int32_t* p = data;
    py::capsule owner(map.release(), [](void* m) { delete static_cast<Mapping*>(m); });
    const auto rows = static_cast<py::ssize_t>(size / width);
    return py::array_t<std::int32_t>({rows, static_cast<py::ssize_t>(width)},
                                     {static_cast<py::ssize_t>(width * sizeof(std::int32_t)),
                                      static_cast<py::ssize_t>(sizeof(std::int32_t))},
                                     p, owner);
  }
};

void require_int32_indices(const ContactSet& set) {
  if (set.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw InputError(Where{set.source, 0, 0, ""}, "more than 2^31 - 1 contacts do not fit int32 indices");
}

// The engine and its tolerance: none (the engine's default), or exact text read as `enumerate
// --tolerance T` reads T (a number of the file grammar, >= 0, then its nearest double).
EnumerateOptions enumerate_options(const std::string& engine, const std::optional<std::string>& tolerance) {
  EnumerateOptions o;
  o.engine = engine_from_name(engine);
  if (!tolerance) return o;
  const Where at{"<python>", 0, 0, "tolerance"};
  if (engine_entry(o.engine).exact)
    throw InputError(at, "tolerance applies to the floating-point engines only (" +
                             engine_names(is_tolerant_engine, ", ") + ")");
  const Q q = parse_rational(*tolerance, at);
  if (sgn(q) < 0) throw InputError(at, "a tolerance must be >= 0, got " + to_text(q));
  o.tolerance = q.get_d();
  return o;
}

// The triples of one thread's engine, stored straight into the array (no copy); the runs of a
// row (range) and the verified candidate words (word) are written without a call per triple. With
// several threads the driver hands each worker a fresh() buffer instead: the command line's own
// npy-body sink (little-endian u32 triples), whose bytes write_buffer() appends in anchor order.
class ArraySink final : public BufferedSink {
 public:
  ArraySink(IndexBuffer& out, std::uint32_t n) : out_(out), n_(n) {}
  std::unique_ptr<BufferedSink> fresh() const override { return make_triple_sink(GraspFormat::kNpy, n_, 0); }
  void triple(std::uint32_t i, std::uint32_t j, std::uint32_t k) override {
    out_.push3(i, j, k);
    ++triples;
  }
  void range(std::uint32_t i, std::uint32_t j, std::uint32_t k0, std::uint32_t k1) override {
    std::int32_t* p = out_.reserve(3 * std::size_t{k1 - k0});
    for (std::uint32_t k = k0; k < k1; ++k, p += 3) put(p, i, j, k);
    out_.size += 3 * std::size_t{k1 - k0};
    triples += k1 - k0;
  }
  void word(std::uint32_t i, std::uint32_t j, std::uint32_t base, std::uint64_t mask) override {
    const auto count = static_cast<std::size_t>(std::popcount(mask));
    std::int32_t* p = out_.reserve(3 * count);
    for (; mask; mask &= mask - 1, p += 3) put(p, i, j, base + static_cast<std::uint32_t>(std::countr_zero(mask)));
    out_.size += 3 * count;
    triples += count;
  }
  // The write callback of the enumeration driver (only the threaded path calls it).
  void write_buffer(std::string_view chunk) {
    if constexpr (std::endian::native == std::endian::little) {
      out_.append(chunk);
    } else {
      const auto* b = reinterpret_cast<const unsigned char*>(chunk.data());
      for (std::size_t at = 0; at + 12 <= chunk.size(); at += 12) {
        std::uint32_t v[3];
        for (int c = 0; c < 3; ++c)
          v[c] = std::uint32_t{b[at + 4 * c]} | std::uint32_t{b[at + 4 * c + 1]} << 8 |
                 std::uint32_t{b[at + 4 * c + 2]} << 16 | std::uint32_t{b[at + 4 * c + 3]} << 24;
        out_.push3(v[0], v[1], v[2]);
      }
    }
  }

 private:
  static void put(std::int32_t* p, std::uint32_t i, std::uint32_t j, std::uint32_t k) {
    p[0] = static_cast<std::int32_t>(i);
    p[1] = static_cast<std::int32_t>(j);
    p[2] = static_cast<std::int32_t>(k);
  }
  IndexBuffer& out_;
  std::uint32_t n_;
};

// fc_triples / enumerate: the registry's threads engines (exact, fast) through the command
// line's enumeration driver (as `enumerate --threads T`); the others on one thread, as the
// command line runs them.
// `shard` (k, N): only the triples whose smallest index is in shard k's anchors, as
// `enumerate --shard k/N` (the same cut: the shards' arrays, concatenated, are the whole).
AnchorRange shard_range(const ContactSet& set, const std::optional<std::pair<unsigned, unsigned>>& shard) {
  const auto n = static_cast<std::uint32_t>(set.size());
  if (!shard) return AnchorRange{0, n};
  const auto [k, N] = *shard;
  if (N < 1 || N > (1u << 20) || k >= N)
    throw InputError(Where{"<python>", 0, 0, "shard"}, "shard: expected (k, N) with 0 <= k < N <= 2^20, got (" +
                                                           std::to_string(k) + ", " + std::to_string(N) + ")");
  return shard_anchors(n, k, N);
}

py::array_t<std::int32_t> triples_array(const ContactSet& set, const std::string& engine,
                                        const std::optional<std::string>& tolerance, unsigned threads,
                                        const std::optional<std::pair<unsigned, unsigned>>& shard) {
  require_int32_indices(set);
  const EnumerateOptions o = enumerate_options(engine, tolerance);
  if (threads < 1 || threads > 1024)
    throw InputError(Where{"<python>", 0, 0, "threads"}, "threads: expected an integer from 1 to 1024, got " +
                                                             std::to_string(threads));
  const AnchorRange anchors = shard_range(set, shard);
  check_enumeration(set, o);  // never a garbage answer: the command line's range check (fc_pairs does it too)
  const std::uint64_t n = set.size();
  const std::uint64_t all = n < 3 ? 0 : n * (n - 1) / 2 * (n - 2) / 3;  // C(n, 3), exactly
  IndexBuffer buf(16384, static_cast<std::size_t>(3 * all + 3));  // 64 KiB start: a multiple of the page size
  {
    py::gil_scoped_release release;
    const EngineEntry& engine_row = engine_entry(o.engine);
    if (engine_row.threads) {
      ArraySink sink(buf, static_cast<std::uint32_t>(n));
      const auto write = [&](std::string_view b) { sink.write_buffer(b); };
      EnumerationOptions eo;
      eo.anchors = anchors;
      EngineInput in(set, o.tolerance >= 0 ? o.tolerance : engine_row.default_tolerance);
      engine_row.enumerate(in, threads, sink, write, eo, o.stats, nullptr);
    } else {
      fc_triples(set, [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
        if (i >= anchors.begin && i < anchors.end) buf.push3(i, j, k);
      }, o);
    }
  }
  return buf.release(3);
}

py::array_t<std::int32_t> pairs_array(const ContactSet& set, const std::string& engine,
                                      const std::optional<std::string>& tolerance,
                                      const std::optional<std::pair<unsigned, unsigned>>& shard) {
  require_int32_indices(set);
  const EnumerateOptions o = enumerate_options(engine, tolerance);
  const AnchorRange anchors = shard_range(set, shard);
  std::vector<Pair> pairs;
  {
    py::gil_scoped_release release;
    pairs = fc_pairs(set, o);
  }
  // A shard's pairs: those whose first index is in its anchors (enumerate --pairs --shard).
  std::erase_if(pairs, [&](const Pair& p) { return p[0] < anchors.begin || p[0] >= anchors.end; });
  py::array_t<std::int32_t> a({static_cast<py::ssize_t>(pairs.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t r = 0; r < pairs.size(); ++r) {
    m(static_cast<py::ssize_t>(r), 0) = static_cast<std::int32_t>(pairs[r][0]);
    m(static_cast<py::ssize_t>(r), 1) = static_cast<std::int32_t>(pairs[r][1]);
  }
  return a;
}

// Contacts from rows of exact text: 5 fields (x y nx ny mu) or 6 (x y lx ly rx ry). Each number
// is parsed with the file grammar; messages name "contacts[i].FIELD".
ContactSet contacts_from_text(const std::vector<std::vector<std::string>>& rows, const std::vector<std::string>& ids,
                              const std::string& source) {
  static const char* const normal_fields[] = {"p[0]", "p[1]", "n[0]", "n[1]", "mu"};
  static const char* const edge_fields[] = {"p[0]", "p[1]", "edges[0][0]", "edges[0][1]", "edges[1][0]", "edges[1][1]"};
  std::vector<Contact> contacts;
  contacts.reserve(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::string base = "contacts[" + std::to_string(r) + "]";
    const Where at{source, 0, 0, base};
    const auto& row = rows[r];
    if (row.size() != 5 && row.size() != 6)
      throw InputError(at, "a contact has 5 numbers (x y nx ny mu) or 6 (x y lx ly rx ry), this one has " +
                               std::to_string(row.size()));
    Q v[6];
    for (std::size_t k = 0; k < row.size(); ++k)
      v[k] = parse_rational(row[k], Where{source, 0, 0, base + "." + (row.size() == 5 ? normal_fields : edge_fields)[k]});
    std::string id = r < ids.size() ? ids[r] : std::string();
    if (row.size() == 5)
      contacts.push_back(contact(Vec2{v[0], v[1]}, Vec2{v[2], v[3]}, v[4], at, std::move(id)));
    else
      contacts.push_back(contact_edges(Vec2{v[0], v[1]}, Vec2{v[2], v[3]}, Vec2{v[4], v[5]}, at, std::move(id)));
  }
  return contact_set(std::move(contacts), source);
}

// The nearest doubles of exact values (for plotting and numpy arithmetic; never for deciding).
double approx(const Q& q) {
  bool overflow = false;
  const Q d = nearest_double(q, &overflow);
  if (overflow) return sgn(q) > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  return d.get_d();
}

py::array_t<double> positions_array(const ContactSet& set) {
  py::array_t<double> a({static_cast<py::ssize_t>(set.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t c = 0; c < set.size(); ++c) {
    m(static_cast<py::ssize_t>(c), 0) = approx(set.contacts[c].p.x);
    m(static_cast<py::ssize_t>(c), 1) = approx(set.contacts[c].p.y);
  }
  return a;
}

py::array_t<double> edges_array(const ContactSet& set) {
  py::array_t<double> a({static_cast<py::ssize_t>(set.size()), py::ssize_t{2}, py::ssize_t{2}});
  auto m = a.mutable_unchecked<3>();
  for (std::size_t c = 0; c < set.size(); ++c) {
    const auto i = static_cast<py::ssize_t>(c);
    const Contact& k = set.contacts[c];
    m(i, 0, 0) = approx(k.left.x);
    m(i, 0, 1) = approx(k.left.y);
    m(i, 1, 0) = approx(k.right.x);
    m(i, 1, 1) = approx(k.right.y);
  }
  return a;
}

py::list exact_rows(const ContactSet& set) {
  py::list rows;
  for (const auto& c : set.contacts)
    rows.append(py::make_tuple(to_fraction(c.p.x), to_fraction(c.p.y), to_fraction(c.left.x), to_fraction(c.left.y),
                               to_fraction(c.right.x), to_fraction(c.right.y)));
  return rows;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "exactgrasp: exact enumeration and verification of planar force-closure grasps (C++ core)";
  m.attr("__version__") = "0.1.0";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    }
  });

  py::class_<ContactSet>(m, "Contacts", "A contact set with exact rational coordinates.")
      .def("__len__", &ContactSet::size)
      .def_readonly("source", &ContactSet::source)
      .def("positions", &positions_array, "Positions (n, 2) as the nearest doubles (for plotting; not exact).")
      .def("edges", &edges_array, "Cone edges (n, 2, 2): [c][0] left, [c][1] right, as the nearest doubles.")
      .def("exact", &exact_rows, "Per contact (x, y, lx, ly, rx, ry) as Fractions.")
      .def("ids", [](const ContactSet& s) {
        std::vector<std::string> ids;
        for (const auto& c : s.contacts) ids.push_back(c.id);
        return ids;
      })
      .def("text", [](const ContactSet& s) { return to_text(s); },
           "Plain text the command line reads: one exact 'x y lx ly rx ry' line per contact.")
      .def("__repr__", [](const ContactSet& s) {
        return "<exactgrasp.Contacts n=" + std::to_string(s.size()) + " from " + s.source + ">";
      });

  m.def("_contacts_from_text", &contacts_from_text, py::arg("rows"), py::arg("ids"), py::arg("source"));
  m.def("_read", [](const std::string& path, bool as_double) { return read_contact_file(path, ReadOptions{as_double}); },
        py::arg("path"), py::arg("as_double") = false);
  m.def("_parse", [](const std::string& text, const std::string& name) { return read_contacts(text, name); });

  m.def("_fc_triples", &triples_array, py::arg("contacts"), py::arg("engine"), py::arg("tolerance"), py::arg("threads"),
        py::arg("shard"));
  m.def("_fc_pairs", &pairs_array, py::arg("contacts"), py::arg("engine"), py::arg("tolerance"), py::arg("shard"));

  // Spatial contact sets (docs/spatial.md, docs/python.md "Spatial grasps").
  using ZVector6 = spatial::ZVector<6>;
  py::class_<spatial::SpatialSet>(m, "SpatialContacts", "A spatial contact set (exact; docs/spatial.md).")
      .def("__len__", &spatial::SpatialSet::size)
      .def("text", [](const spatial::SpatialSet& s) { return spatial::canonical_contacts(s); },
           "The canonical contact text exactgrasp-check reads (certify --contacts-out).")
      .def("edge_counts", [](const spatial::SpatialSet& s) {
        std::vector<std::size_t> counts;
        for (const auto& c : s.contacts) counts.push_back(c.edges.size());
        return counts;
      }, "The number of cone edges of each contact.")
      .def("__repr__", [](const spatial::SpatialSet& s) {
        return "<exactgrasp.SpatialContacts n=" + std::to_string(s.size()) + ">";
      });
  m.def("_spatial_dimension", [](const std::string& path) { return spatial::contact_file_dimension(path); });
  m.def("_spatial_read", [](const std::string& path, bool as_double) {
    spatial::SpatialReadOptions o;
    o.base.as_double = as_double;
    return spatial::read_spatial_contact_file(path, o);
  });
  m.def("_spatial_parse", [](const std::string& text, const std::string& name, int edges_count) {
    spatial::SpatialReadOptions o;
    o.edges_count = edges_count;
    return spatial::read_spatial_contacts(text, name, o);
  });
  m.def("_spatial_fc", [](const spatial::SpatialSet& s, std::size_t fingers, unsigned threads) {
    if (fingers < 2 || fingers > 8)
      throw InputError(Where{"<python>", 0, 0, "fingers"}, "fingers: expected an integer from 2 to 8, got " + std::to_string(fingers));
    if (threads < 1 || threads > 1024)
      throw InputError(Where{"<python>", 0, 0, "threads"}, "threads: expected an integer from 1 to 1024, got " + std::to_string(threads));
    std::vector<std::int32_t> out;
    {
      py::gil_scoped_release release;
      const auto prepared = spatial::prepare(s);
      spatial::for_each_grasp(prepared, fingers, [&](std::span<const std::uint32_t> g, const spatial::Decision<6>& d) {
        if (d.fc) out.insert(out.end(), g.begin(), g.end());
      }, threads);
    }
    py::array_t<std::int32_t> a({static_cast<py::ssize_t>(out.size() / fingers), static_cast<py::ssize_t>(fingers)});
    std::copy(out.begin(), out.end(), a.mutable_data());
    return a;
  });
  m.def("_spatial_is_fc", [](const spatial::SpatialSet& s, const std::vector<long long>& g) {
    std::vector<std::uint32_t> grasp;
    for (auto i : g) {
      if (i < 0 || static_cast<std::size_t>(i) >= s.size())
        throw InputError(Where{"<python>", 0, 0, "grasp"}, "contact index " + std::to_string(i) + " is out of range: the set has " +
                                                               std::to_string(s.size()) + " contacts");
      grasp.push_back(static_cast<std::uint32_t>(i));
    }
    std::sort(grasp.begin(), grasp.end());
    if (std::adjacent_find(grasp.begin(), grasp.end()) != grasp.end())
      throw InputError(Where{"<python>", 0, 0, "grasp"}, "a contact is repeated in the grasp");
    py::gil_scoped_release release;
    std::vector<ZVector6> z;
    for (const auto& w : spatial::grasp_wrenches(s, grasp)) z.push_back(spatial::primitive<6>(w));
    return spatial::decide<6>(z).fc;
  });

  m.def("_is_force_closure", [](const ContactSet& s, const std::vector<long long>& g) {
    const Grasp grasp = grasp_of(s, g, kPython);
    py::gil_scoped_release release;
    return is_force_closure(s, grasp);
  });
  m.def("_margin", [](const ContactSet& s, const std::vector<long long>& g) {
    const Grasp grasp = grasp_of(s, g, kPython);
    Margin mg;
    {
      py::gil_scoped_release release;
      mg = margin(s, grasp);
    }
    return py::make_tuple(to_fraction(mg.value), wrench_fractions(mg.direction));
  });

  // The Ferrari–Canny epsilon (docs/quality.md). Rationals arrive as text in the number syntax.
  // The parameters of docs/quality.md from the Python layer's texts (ValueError on bad names).
  const auto quality_params = [](const std::string& metric, const std::string& cx, const std::string& cy,
                                 const std::string& torque_scale, const std::string& normalise, int digits) {
    QualityParams p;
    if (metric == "L1") p.metric = QualityMetric::L1;
    else if (metric == "Linf") p.metric = QualityMetric::Linf;
    else throw py::value_error("metric is 'L1' or 'Linf', got '" + metric + "'");
    if (normalise == "normal") p.normalisation = ForceNormalisation::UnitNormal;
    else if (normalise == "edge") p.normalisation = ForceNormalisation::UnitEdge;
    else if (normalise == "none") p.normalisation = ForceNormalisation::None;
    else throw py::value_error("normalise is 'normal', 'edge' or 'none', got '" + normalise + "'");
    p.center = {parse_rational(cx, Where{"<python>", 0, 0, "center[0]"}),
                parse_rational(cy, Where{"<python>", 0, 0, "center[1]"})};
    if (torque_scale == "max-radius") p.max_radius = true;
    else p.torque_scale = parse_rational(torque_scale, Where{"<python>", 0, 0, "torque_scale"});
    p.digits = digits;
    return p;
  };
  m.def("_quality", [quality_params](const ContactSet& s, const std::vector<long long>& g, const std::string& metric,
                                     const std::string& cx, const std::string& cy, const std::string& torque_scale,
                                     const std::string& normalise, int digits) {
    const Grasp grasp = grasp_of(s, g, kPython);
    const QualityParams p = quality_params(metric, cx, cy, torque_scale, normalise, digits);
    Quality q;
    try {
      py::gil_scoped_release release;
      q = grasp_quality(s, grasp, p);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
    py::list facet;
    if (q.fc)
      for (auto k : q.facet) facet.append(quality_point_name(grasp, p.metric, k));
    return py::make_tuple(q.fc, q.rational, q.rational ? to_fraction(q.eps2) : py::none(),
                          q.eps ? to_fraction(*q.eps) : py::none(), to_fraction(q.lower), to_fraction(q.upper), facet);
  });

  // fc_triples(min_quality=, top=): positions of the kept triples (rank_by_quality).
  m.def("_rank_by_quality", [quality_params](const ContactSet& s, const std::vector<std::vector<long long>>& grasps,
                                             const std::string& metric, const std::string& cx, const std::string& cy,
                                             const std::string& torque_scale, const std::string& normalise,
                                             const std::string& min_quality, long long top) {
    const QualityParams p = quality_params(metric, cx, cy, torque_scale, normalise, 20);
    std::vector<Grasp> gs;
    for (const auto& g : grasps) gs.push_back(grasp_of(s, g, kPython));
    std::optional<Q> min;
    if (!min_quality.empty()) min = parse_rational(min_quality, Where{"<python>", 0, 0, "min_quality"});
    std::optional<std::uint64_t> t;
    if (top > 0) t = static_cast<std::uint64_t>(top);
    std::vector<std::size_t> kept;
    try {
      py::gil_scoped_release release;
      kept = rank_by_quality(s, gs, p, min, t);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
    return kept;
  });

  // certify_quality(): the text certify --quality writes (docs/formats.md "Quality certificates").
  m.def("_certify_quality", [quality_params](const ContactSet& s, const std::vector<std::vector<long long>>& grasps,
                                             const std::string& metric, const std::string& cx, const std::string& cy,
                                             const std::string& torque_scale, const std::string& normalise, std::size_t arity) {
    const QualityParams p = quality_params(metric, cx, cy, torque_scale, normalise, 20);
    std::vector<Grasp> gs;
    for (const auto& g : grasps) {
      Grasp h = grasp_of(s, g, kPython);
      if (h.size() != arity)
        throw InputError(Where{"<python>", 0, 0, "grasps"}, "a grasp of " + std::to_string(h.size()) + " contact(s); expected " +
                                                                 std::to_string(arity) + (arity == 2 ? " (pairs=True)" : " (triples)"));
      std::sort(h.begin(), h.end());
      gs.push_back(std::move(h));
    }
    std::string out = quality_certificate_header(arity, s.size(), p) + "\n";
    try {
      py::gil_scoped_release release;
      for (const auto& g : gs) out += quality_certificate_line(g, quality_certificate(s, g, p)) + "\n";
    } catch (const QualityNotRational& e) {
      throw InputError(Where{"<python>", 0, 0, e.contact < s.size() ? "contact " + std::to_string(e.contact) : ""}, e.what());
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
    return out;
  });
  // check_quality(): the same check as check --quality (check_quality_certificates).
  m.def("_check_quality", [quality_params](const ContactSet& s, const std::string& text, const std::string& path,
                                           std::size_t arity, const std::string& metric, const std::string& cx,
                                           const std::string& cy, const std::string& torque_scale, const std::string& normalise,
                                           const std::string& claim, const std::string& value) {
    const QualityParams p = quality_params(metric, cx, cy, torque_scale, normalise, 20);
    const Q v = parse_rational(value, Where{"<python>", 0, 0, claim});
    if (sgn(v) < 0) throw py::value_error(claim + " must be >= 0");
    const EpsClaim kind = claim == "claim_eps2" ? EpsClaim::Equal : claim == "at_least_eps2" ? EpsClaim::AtLeast : EpsClaim::AtMost;
    QualityCertificateCheck r;
    {
      py::gil_scoped_release release;
      r = check_quality_certificates(s, arity, p, kind, v, text, path, "<python>");
    }
    py::list failures;
    for (const auto& [line, why] : r.failures) failures.append(py::make_tuple(line, why));
    return py::make_tuple(r.refused, r.header, r.expected_header, r.lines, r.fails, failures, r.about);
  });

  py::class_<Certificate>(m, "Certificate", "A proof that a grasp is (fc) or is not force closure.")
      .def_property_readonly("grasp", [](const Certificate& c) { return py::tuple(py::cast(c.grasp)); })
      .def_readonly("fc", &Certificate::fc)
      .def_readonly("cover", &Certificate::cover, "not fc: the grasp lists a cover's contacts (all its grasps).")
      .def_property_readonly("basis", [](const Certificate& c) { return py::tuple(py::cast(c.basis)); })
      .def_property_readonly("lambdas", [](const Certificate& c) { return fraction_list(c.lambda); },
                             "fc: one λ > 0 per boundary wrench with Σ λ w = 0.")
      .def_property_readonly("normal", [](const Certificate& c) -> py::object {
        if (c.fc) return py::none();
        return wrench_fractions(c.normal);
      }, "not fc: v ≠ 0 with v·w ≥ 0 for every boundary wrench.")
      .def("json", &certificate_json_line, "The certificate's JSON line (formats.md), as `certify` writes it.")
      .def("__repr__", [](const Certificate& c) {
        std::string g;
        for (auto k : c.grasp) g += (g.empty() ? "" : ", ") + std::to_string(k);
        return "<exactgrasp.Certificate (" + g + ") " + (c.fc ? "FC" : "not FC") + ">";
      });
  m.def("_certificate", [](const ContactSet& s, const std::vector<long long>& g) {
    const Grasp grasp = grasp_of(s, g, kPython);
    py::gil_scoped_release release;
    return certificate(s, grasp);
  });
  m.def("_check", [](const ContactSet& s, const Certificate& c, std::size_t arity) {
    if (c.grasp.empty() || c.grasp.back() >= s.size())  // the reader's shape check, for hand-built ones
      throw InputError(kPython, "the certificate's grasp does not index this contact set");
    py::gil_scoped_release release;
    return check(s, c, arity);
  }, py::arg("contacts"), py::arg("certificate"), py::arg("arity") = 0);
  m.def("_read_certificates", [](const std::string& text, const std::string& name, const ContactSet& s) {
    return read_certificates(text, name, s.size());
  });
  m.def("_read_file", [](const std::string& path) { return py::bytes(read_file(path)); });

  py::class_<VerifiedDifference>(m, "Difference", "A grasp on which the reported list and the exact truth differ.")
      .def_property_readonly("grasp", [](const VerifiedDifference& d) { return py::tuple(py::cast(d.grasp)); })
      .def_readonly("missing", &VerifiedDifference::missing, "FC but not reported (else: reported but not FC).")
      .def_property_readonly("kind", [](const VerifiedDifference& d) { return d.missing ? "missing" : "extra"; })
      .def_readonly("tolerated", &VerifiedDifference::tolerated,
                    "Within the tolerance band (tolerate_margin / tolerate_zero): not counted in missing/extra.")
      .def_property_readonly("label", [](const VerifiedDifference& d) {
        return std::string(d.tolerated ? "tolerated-" : "") + (d.missing ? "missing" : "extra");
      }, "As the text report names it: missing, extra, tolerated-missing, tolerated-extra.")
      .def_readonly("line", &VerifiedDifference::line, "extra: the 1-based position where it was first reported.")
      .def_readonly("explained", &VerifiedDifference::explained)
      .def_property_readonly("fc", [](const VerifiedDifference& d) { return d.missing; })
      .def_property_readonly("key", [](const VerifiedDifference& d) { return d.explanation.key; })
      .def_property_readonly("reason", [](const VerifiedDifference& d) { return d.explanation.reason; })
      .def_property_readonly("details", [](const VerifiedDifference& d) { return d.explanation.details; })
      .def_property_readonly("conditions", [](const VerifiedDifference& d) { return d.explanation.conditions; })
      .def_property_readonly("margin", [](const VerifiedDifference& d) -> py::object {
        if (!d.explained) return py::none();
        return to_fraction(d.explanation.margin);
      }, "The exact signed margin (Fraction): > 0 iff FC.")
      .def_property_readonly("margin_float", [](const VerifiedDifference& d) -> py::object {
        if (!d.explained) return py::none();
        return py::float_(d.explanation.margin.get_d());
      })
      .def_property_readonly("direction", [](const VerifiedDifference& d) -> py::object {
        if (!d.explained) return py::none();
        return wrench_fractions(d.explanation.direction);
      })
      .def_property_readonly("certificate", [](const VerifiedDifference& d) -> py::object {
        if (!d.explained) return py::none();
        return py::cast(d.certificate);
      })
      .def_property_readonly("lines", [](const VerifiedDifference& d) {
        return d.explained ? explanation_lines(d.explanation) : std::vector<std::string>{};
      }, "The explanation as the text report prints it.")
      .def("__repr__", [](const VerifiedDifference& d) {
        std::string g;
        for (auto k : d.grasp) g += (g.empty() ? "" : ", ") + std::to_string(k);
        return "<exactgrasp.Difference " + std::string(d.tolerated ? "tolerated-" : "") + (d.missing ? "missing" : "extra") + " (" + g + ") " +
               d.explanation.key + ">";
      });

  py::class_<VerifyResult>(m, "VerifyReport", "The diff of a reported grasp list against the exact truth.")
      .def_property_readonly("missing", [](const VerifyResult& r) { return r.counts.missing; })
      .def_property_readonly("extra", [](const VerifyResult& r) { return r.counts.extra; })
      .def_property_readonly("agree", [](const VerifyResult& r) { return r.counts.agree; })
      .def_property_readonly("tolerated_missing", [](const VerifyResult& r) { return r.counts.tolerated_missing; })
      .def_property_readonly("tolerated_extra", [](const VerifyResult& r) { return r.counts.tolerated_extra; })
      .def_property_readonly("tolerated", [](const VerifyResult& r) {
        return r.counts.tolerated_missing + r.counts.tolerated_extra;
      })
      .def_property_readonly("unlisted", [](const VerifyResult& r) { return r.counts.unlisted; },
                             "subset=True: FC grasps not in the list (not differences).")
      .def_property_readonly("reported", [](const VerifyResult& r) { return r.counts.reported; })
      .def_property_readonly("duplicate_lines", [](const VerifyResult& r) { return r.counts.duplicate_lines; })
      .def_property_readonly("duplicate_grasps", [](const VerifyResult& r) { return r.counts.duplicate_grasps; })
      .def_readonly("subset", &VerifyResult::subset)
      .def_readonly("index_base", &VerifyResult::index_base)
      .def_property_readonly("tolerate_margin", [](const VerifyResult& r) -> py::object {
        if (!r.tolerance.band) return py::none();
        return to_fraction(*r.tolerance.band);
      }, "The tolerance band EPS as a Fraction (None without one).")
      .def_property_readonly("tolerate_zero", [](const VerifyResult& r) { return r.tolerance.zero; })
      .def_property_readonly("tolerance", [](const VerifyResult& r) -> py::object {
        if (!r.tolerance.active()) return py::none();
        return py::str(r.tolerance.describe());
      }, "The band in words, as the report states it (None without one).")
      .def_property_readonly("ok", &VerifyResult::ok)
      .def("__bool__", &VerifyResult::ok)
      .def_readonly("differences", &VerifyResult::differences)
      .def_property_readonly("duplicates", [](const VerifyResult& r) {
        py::list l;
        for (const auto& d : r.duplicates)
          l.append(py::make_tuple(py::tuple(py::cast(d.grasp)), d.times, py::cast(d.lines)));
        return l;
      }, "(grasp, times listed, first lines) per grasp listed more than once.")
      .def_property_readonly("summary", [](const VerifyResult& r) {
        const auto table = [](const std::map<std::string, ReasonSummary::Entry>& t) {
          py::dict d;
          for (const auto& [key, e] : t) d[py::str(key)] = e.count;
          return d;
        };
        py::dict d;
        d["missing"] = table(r.summary.missing);
        d["extra"] = table(r.summary.extra);
        d["tolerated_missing"] = table(r.summary.tolerated_missing);
        d["tolerated_extra"] = table(r.summary.tolerated_extra);
        d["unexplained"] = r.summary.unexplained;
        return d;
      }, "The explained differences counted by reason key, as the report's summary: {'missing': {key: "
         "count}, 'extra': ..., 'tolerated_missing': ..., 'tolerated_extra': ..., 'unexplained': n}.")
      .def_property_readonly("margins", [](const VerifyResult& r) -> py::object {
        if (r.ranking.empty()) return py::none();
        py::list l;
        for (const auto& x : r.margins) l.append(py::make_tuple(py::tuple(py::cast(x.grasp)), x.line, to_fraction(x.margin)));
        return l;
      }, "margins=True: (grasp, line, exact margin) per listed grasp, in list order.")
      .def_property_readonly("ranked", [](const VerifyResult& r) -> py::object {
        if (r.ranking.empty()) return py::none();
        return py::bool_(r.ranked);
      }, "margins=True: whether no listed margin is larger than the one before it (best first).")
      .def_property_readonly("ranking", [](const VerifyResult& r) -> py::object {
        if (r.ranking.empty()) return py::none();
        return py::str(r.ranking);
      }, "margins=True: the report's ranking sentence.")
      .def("__repr__", [](const VerifyResult& r) {
        std::string s = "<exactgrasp.VerifyReport missing " + std::to_string(r.counts.missing) + " extra " +
                        std::to_string(r.counts.extra) + " agree " + std::to_string(r.counts.agree);
        if (r.subset) s += " unlisted " + std::to_string(r.counts.unlisted);
        if (r.tolerance.active()) s += " tolerated " + std::to_string(r.counts.tolerated_missing + r.counts.tolerated_extra);
        return s + ">";
      });
  // verify(): a grasp array (rendered as the plain list and read by the command line's reader,
  // so that its errors are the command line's) or a grasp-list file, with verify's options.
  m.def("_verify", [](const ContactSet& s, py::object grasps, const std::string& path, std::size_t arity,
                      std::size_t max_explained, py::object band, bool zero, bool subset, bool margins, bool one_based,
                      bool header, const std::string& columns, bool ids) {
    VerifyOptions o;
    o.arity = arity;
    o.max_explained = max_explained;
    o.subset = subset;
    o.margins = margins;
    o.index_base = one_based ? 1 : 0;
    o.tolerance.zero = zero;
    if (!band.is_none()) {
      const std::string text = py::cast<std::string>(band);
      const Q q = parse_rational(text, Where{"<python>", 0, 0, "tolerate_margin"});
      if (sgn(q) < 0)
        throw InputError(Where{"<python>", 0, 0, "tolerate_margin"},
                         "tolerate_margin needs EPS >= 0 (a bound on |margin|), got '" + text + "'");
      o.tolerance.band = q;
    }
    ReportFormat f;
    f.header = header;
    f.ids = ids;
    if (!columns.empty()) f.columns = parse_column_list(columns);
    if (!path.empty()) {
      py::gil_scoped_release release;
      return verify_file(s, path, o, f);
    }
    const auto a = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(grasps);
    if (!a || a.ndim() != 2 || static_cast<std::size_t>(a.shape(1)) != arity)
      throw InputError(Where{"<reported>", 0, 0, ""}, "the grasps must be a (K, " + std::to_string(arity) + ") array");
    std::string text;
    text.reserve(static_cast<std::size_t>(a.shape(0)) * arity * 6);
    const long long* p = a.data();
    for (py::ssize_t r = 0; r < a.shape(0); ++r) {
      for (std::size_t k = 0; k < arity; ++k, ++p) {
        if (k) text += ' ';
        text += std::to_string(*p);
      }
      text += '\n';
    }
    py::gil_scoped_release release;
    return verify_text(s, text, "<reported>", o, f);
  });
  m.def("_read_grasp_file", [](const std::string& path, std::size_t arity, const ContactSet& s) {
    const GraspList list = read_grasp_file(path, arity, s.size());
    py::array_t<std::int64_t> a({static_cast<py::ssize_t>(list.size()), static_cast<py::ssize_t>(arity)});
    auto m2 = a.mutable_unchecked<2>();
    for (std::size_t r = 0; r < list.size(); ++r)
      for (std::size_t k = 0; k < arity; ++k)
        m2(static_cast<py::ssize_t>(r), static_cast<py::ssize_t>(k)) = list.grasps[r].indices[k];
    return a;
  });

  py::class_<fuzz::Generated>(m, "Generated", "One generated (degenerate) contact set of a fuzz family.")
      .def_readonly("contacts", &fuzz::Generated::set)
      .def_readonly("family", &fuzz::Generated::family)
      .def_readonly("roles", &fuzz::Generated::roles, "Boundary-wrench indices the degeneracy is about (2c left, 2c+1 right).")
      .def_readonly("moved", &fuzz::Generated::moved)
      .def_readonly("near_bits", &fuzz::Generated::near_bits)
      .def_readonly("near_side", &fuzz::Generated::near_side)
      .def("__repr__", [](const fuzz::Generated& g) {
        return "<exactgrasp.Generated " + g.family + " n=" + std::to_string(g.set.size()) + ">";
      });
  m.def("_generate", [](const std::string& family, std::uint64_t seed, std::size_t min_n, std::size_t max_n) {
    fuzz::GenOptions o;
    o.min_n = min_n;
    o.max_n = max_n;
    return generate(family, seed, o);
  });
  m.def("families", &family_names, "The names of the generator families (docs/fuzzing.md).");
}
