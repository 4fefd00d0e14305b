#pragma once
// A fixed set of worker threads for evaluating a batch of independent points. The caller takes
// part in the work, so a pool of 1 runs everything on the calling thread. Indices are handed out
// in chunks from an atomic counter, and idle workers spin briefly before sleeping, because the
// GA's batches are a few hundred microseconds apart and a futex wake-up costs tens of them.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sextic {

class ThreadPool {
 public:
  // More threads than this is a mistake (an unsigned -1, a typo): each one costs a stack and a
  // process-table slot, and evaluations of one batch gain nothing from more threads than points.
  static constexpr std::size_t kMaxThreads = 256;

  // threads = 0 means one per hardware core. Throws std::invalid_argument above kMaxThreads, and
  // std::system_error (after stopping the threads already started) when a thread cannot start.
  explicit ThreadPool(std::size_t threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  std::size_t size() const noexcept { return workers_.size() + 1; }

  // Calls body(i) for every i in [0, count), spread over the threads; returns when all are done.
  // The first exception thrown by a body is rethrown here. Threads take `chunk` consecutive
  // indices at a time; 0 picks a few chunks per thread (for many cheap, similar bodies), 1 suits
  // few long ones of unequal cost.
  void parallel_for(std::size_t count, const std::function<void(std::size_t)>& body, std::size_t chunk = 0);

  static std::size_t hardware_threads() noexcept;

 private:
  void work();
  void worker_loop();
  void stop_workers() noexcept;

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(std::size_t)>* body_ = nullptr;
  std::size_t count_ = 0;
  std::size_t chunk_ = 1;
  std::atomic<std::size_t> next_{0};
  std::atomic<std::size_t> active_{0};
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<bool> stopping_{false};
  std::exception_ptr error_;  // guarded by mutex_
};

}  // namespace sextic
