#include "exactgrasp/spatial/enumerate.hpp"

#include <stdexcept>
#include <thread>

namespace exactgrasp::spatial {

PreparedSet prepare(const SpatialSet& set) {
  PreparedSet p;
  p.wrenches.reserve(set.size());
  p.scaled.reserve(set.size());
  for (const auto& c : set.contacts) {
    std::vector<ZVector<6>> w;
    std::vector<Scaled<6>> s;
    for (const auto& x : contact_wrenches(c)) {
      w.push_back(primitive<6>(x));
      s.push_back(scaled<6>(w.back()));
    }
    p.wrenches.push_back(std::move(w));
    p.scaled.push_back(std::move(s));
  }
  return p;
}

std::vector<ZVector<6>> grasp_primitive_wrenches(const PreparedSet& set, std::span<const std::uint32_t> grasp) {
  std::vector<ZVector<6>> w;
  for (auto i : grasp) {
    if (i >= set.size()) throw std::out_of_range("grasp: contact index out of range");
    w.insert(w.end(), set.wrenches[i].begin(), set.wrenches[i].end());
  }
  return w;
}

Decision<6> decide_grasp(const PreparedSet& set, std::span<const std::uint32_t> grasp, Method method) {
  std::vector<Scaled<6>> s;
  for (auto i : grasp) {
    if (i >= set.size()) throw std::out_of_range("grasp: contact index out of range");
    s.insert(s.end(), set.scaled[i].begin(), set.scaled[i].end());
  }
  const auto w = grasp_primitive_wrenches(set, grasp);
  return decide<6>(w, method, s);
}

std::uint64_t grasp_count(std::uint64_t n, std::size_t fingers) {
  if (fingers > n) return 0;
  mpz_class c;
  mpz_bin_uiui(c.get_mpz_t(), static_cast<unsigned long>(n), static_cast<unsigned long>(fingers));
  return mpz_sizeinbase(c.get_mpz_t(), 2) > 63 ? UINT64_MAX : static_cast<std::uint64_t>(c.get_ui());
}

namespace {
// The next k-subset of {0..n-1} in lexicographic order; false after the last.
bool next_subset(std::vector<std::uint32_t>& g, std::uint32_t n) {
  const std::size_t k = g.size();
  std::size_t i = k;
  while (i > 0 && g[i - 1] == n - k + (i - 1)) --i;
  if (i == 0) return false;
  ++g[i - 1];
  for (std::size_t j = i; j < k; ++j) g[j] = g[j - 1] + 1;
  return true;
}
}  // namespace

void for_each_grasp(const PreparedSet& set, std::size_t fingers,
                    const std::function<void(std::span<const std::uint32_t>, const Decision<6>&)>& visit,
                    unsigned threads, Method method) {
  const auto n = static_cast<std::uint32_t>(set.size());
  if (fingers == 0 || fingers > n) return;
  std::vector<std::uint32_t> g(fingers);
  for (std::size_t i = 0; i < fingers; ++i) g[i] = static_cast<std::uint32_t>(i);
  if (threads <= 1) {
    do visit(g, decide_grasp(set, g, method));
    while (next_subset(g, n));
    return;
  }
  // In batches: the grasps of a batch are decided by `threads` workers, then visited in order.
  constexpr std::size_t kBatch = 4096;
  bool more = true;
  while (more) {
    std::vector<std::vector<std::uint32_t>> batch;
    while (more && batch.size() < kBatch) {
      batch.push_back(g);
      more = next_subset(g, n);
    }
    std::vector<Decision<6>> out(batch.size());
    std::vector<std::thread> pool;
    std::vector<std::exception_ptr> errors(threads);
    for (unsigned t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        try {
          for (std::size_t k = t; k < batch.size(); k += threads) out[k] = decide_grasp(set, batch[k], method);
        } catch (...) {
          errors[t] = std::current_exception();
        }
      });
    for (auto& th : pool) th.join();
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
    for (std::size_t k = 0; k < batch.size(); ++k) visit(batch[k], out[k]);
  }
}

}  // namespace exactgrasp::spatial
