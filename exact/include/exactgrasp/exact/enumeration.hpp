// An enumeration run: the engine over a range of anchors, on one thread or several, its output
// handed on in canonical order (docs/engine.md, "Threads, shards and output").
//
// With T > 1 threads each thread has its own kernel (a kernel keeps scratch and counters and is
// not shared) and its own engine, started from the FC pairs the first one computed. Threads take
// anchors in order from a counter and encode each anchor's triples into a buffer of their own;
// the calling thread writes the buffers in anchor order. At most `window` anchors are in flight,
// so memory is bounded by T kernels and engines plus `window` per-anchor outputs (an anchor owns
// at most C(n − 1, 2) triples), never by the total output K. The bytes written are the same, in
// the same order, whatever T is.
#pragma once
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string_view>
#include <thread>
#include <vector>

#include "exactgrasp/engine/engine.hpp"
#include "exactgrasp/exact/triple_sink.hpp"

namespace exactgrasp {

struct EnumerationOptions {
  AnchorRange anchors;  // end == 0: every anchor
  // Called on the writing thread after each anchor's output is written: anchors written so far,
  // the cost (anchor_cost) done and in all, triples so far.
  std::function<void(std::uint32_t done, double cost_done, double cost_total, std::uint64_t triples)> progress;
  std::size_t flush_bytes = std::size_t{1} << 20;  // write the one-thread buffer out past this
  CaseBMode case_b = CaseBMode::rows;               // docs/engine.md step 4
  CSweepMode c_sweep = CSweepMode::adaptive;        // docs/engine.md step 5
};

// Enumerates the FC triples of anchors opt.anchors with one engine per kernel (kernels.size()
// threads; all kernels over the same contacts), encoding them into `sink` (one thread) or into
// sink.fresh() buffers (several), and hands the bytes to `write` in canonical order. Returns the
// number of triples. Exceptions from a worker or from `write` stop every thread and propagate.
template <class K>
std::uint64_t enumerate_triples(const std::vector<const K*>& kernels, BufferedSink& sink,
                                const std::function<void(std::string_view)>& write, const EnumerationOptions& opt,
                                EngineStats* stats) {
  const auto n = static_cast<std::uint32_t>(kernels.front()->contacts());
  const std::uint32_t first = opt.anchors.end ? opt.anchors.begin : 0;
  const std::uint32_t last = opt.anchors.end ? std::min(opt.anchors.end, n) : n;
  std::uint64_t cost_total = 0;
  for (std::uint32_t a = first; a < last; ++a) cost_total += anchor_cost(n, a);
  Engine<K> lead(*kernels.front(), opt.case_b);
  lead.set_c_sweep(opt.c_sweep);
  lead.fc_pairs();
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t triples = 0;
  std::uint64_t cost_done = 0;

  if (kernels.size() == 1 || last - first < 2) {
    for (std::uint32_t a = first; a < last; ++a) {
      lead.anchor_fc_triples(a, sink);
      if (sink.bytes.size() >= opt.flush_bytes) write(sink.bytes), sink.bytes.clear();
      cost_done += anchor_cost(n, a);
      if (opt.progress)
        opt.progress(a + 1 - first, static_cast<double>(cost_done), static_cast<double>(cost_total), sink.triples);
    }
    if (!sink.bytes.empty()) write(sink.bytes), sink.bytes.clear();
    triples = sink.triples;
    lead.stats.seconds_triples += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stats) *stats = lead.stats;
    return triples;
  }

  const std::size_t T = kernels.size();
  const std::size_t window = 2 * T + 2;
  std::vector<std::unique_ptr<Engine<K>>> engines;
  for (std::size_t t = 0; t < T; ++t) engines.push_back(std::make_unique<Engine<K>>(*kernels[t], lead));
  std::vector<std::unique_ptr<BufferedSink>> slot(window);
  std::vector<char> ready(window, 0);
  std::vector<std::unique_ptr<BufferedSink>> pool;
  std::mutex m;
  std::condition_variable cv;
  std::uint32_t next = first, written = first;
  bool stop = false;
  std::exception_ptr error;

  auto worker = [&](std::size_t t) {
    try {
      for (;;) {
        std::uint32_t a;
        std::unique_ptr<BufferedSink> buf;
        {
          std::unique_lock<std::mutex> lk(m);
          cv.wait(lk, [&] { return stop || next >= last || next < written + window; });
          if (stop || next >= last) return;
          a = next++;
          if (!pool.empty()) buf = std::move(pool.back()), pool.pop_back();
        }
        if (!buf) buf = sink.fresh();
        engines[t]->anchor_fc_triples(a, *buf);
        {
          std::lock_guard<std::mutex> lk(m);
          slot[a % window] = std::move(buf);
          ready[a % window] = 1;
        }
        cv.notify_all();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lk(m);
      if (!error) error = std::current_exception();
      stop = true;
      cv.notify_all();
    }
  };
  std::vector<std::thread> threads;
  auto join = [&] {
    {
      std::lock_guard<std::mutex> lk(m);
      stop = true;
    }
    cv.notify_all();
    for (auto& th : threads)
      if (th.joinable()) th.join();
  };
  try {
    for (std::size_t t = 0; t < T; ++t) threads.emplace_back(worker, t);
    for (std::uint32_t a = first; a < last; ++a) {
      std::unique_ptr<BufferedSink> buf;
      {
        std::unique_lock<std::mutex> lk(m);
        cv.wait(lk, [&] { return stop || ready[a % window]; });
        if (error) break;
        buf = std::move(slot[a % window]);
        ready[a % window] = 0;
      }
      if (!buf->bytes.empty()) write(buf->bytes);
      triples += buf->triples;
      cost_done += anchor_cost(n, a);
      buf->bytes.clear();
      buf->triples = 0;
      {
        std::lock_guard<std::mutex> lk(m);
        written = a + 1;
        pool.push_back(std::move(buf));
      }
      cv.notify_all();
      if (opt.progress)
        opt.progress(a + 1 - first, static_cast<double>(cost_done), static_cast<double>(cost_total), triples);
    }
  } catch (...) {
    join();
    throw;
  }
  join();
  if (error) std::rethrow_exception(error);
  EngineStats total = lead.stats;
  for (const auto& e : engines) add_stats(total, e->stats);  // stats.hpp
  total.seconds_triples += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stats) *stats = total;
  return triples;
}

}  // namespace exactgrasp
