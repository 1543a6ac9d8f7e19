#pragma once
// A minimal parallel loop for the reader's two embarrassingly parallel stages (header scan and
// pixel decoding). Two threads already hide most file I/O latency and use both cores of a
// typical workstation; more threads gain little for DICOM and cost memory for decoder buffers.
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstddef>
#include <thread>
#include <vector>

namespace fivrs::dicom {

// FIVRS_DICOM_THREADS=n overrides (1 = everything on the calling thread).
inline int defaultThreadCount() {
  if (const char* env = std::getenv("FIVRS_DICOM_THREADS"))
    if (const int n = std::atoi(env); n > 0) return std::min(n, 16);
  const unsigned hw = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hw, 1u, 2u));
}

// Calls body(index, worker) for every index in [0, n); worker is 0..threads-1 and lets the body
// keep per-thread scratch buffers. Items are handed out one at a time, so uneven item costs
// (a multi-frame file next to single slices) still balance. Blocks until every item is done.
template <typename Body> void parallelFor(std::size_t n, int threads, Body&& body) {
  const int workers = static_cast<int>(std::min<std::size_t>(n, static_cast<std::size_t>(
                                                                     std::max(threads, 1))));
  if (workers <= 1) {
    for (std::size_t i = 0; i < n; ++i) body(i, 0);
    return;
  }
  std::atomic<std::size_t> next{0};
  auto run = [&](int worker) {
    for (std::size_t i = next++; i < n; i = next++) body(i, worker);
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(run, w);
  run(0);
  for (auto& t : pool) t.join();
}

}  // namespace fivrs::dicom
