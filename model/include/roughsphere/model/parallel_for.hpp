#pragma once
// Runs body(i) for i in [0, count) on a pool of threads that take the next index as they finish
// (dynamic scheduling: solves differ in cost). Each index is run exactly once and by the same code
// whatever the thread count, so results written to slot i are deterministic. progress(done, count)
// is called after each index, never concurrently.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace roughsphere {

/// threads = 0 means one per hardware thread.
inline void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& body,
                         const std::function<void(std::size_t, std::size_t)>& progress = {}) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t pool_size = std::min<std::size_t>(threads > 0 ? static_cast<std::size_t>(threads) : hw,
                                                      std::max<std::size_t>(1, count));
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex progress_mutex;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      body(i);
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(++done, count);
      }
    }
  };
  if (pool_size == 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < pool_size; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace roughsphere
