#include "sextic/support/thread_pool.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

namespace sextic {
namespace {

// How long an idle thread polls before it sleeps: longer than the gap between two GA batches.
constexpr auto kSpin = std::chrono::microseconds(200);

template <class Ready>
bool spin_until(Ready&& ready) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int i = 0;; ++i) {
    if (ready()) return true;
    if ((i & 63) == 63 && std::chrono::steady_clock::now() > until) return false;
    std::this_thread::yield();
  }
}

}  // namespace

std::size_t ThreadPool::hardware_threads() noexcept {
  return std::max<std::size_t>(1, std::thread::hardware_concurrency());
}

ThreadPool::ThreadPool(std::size_t threads) {
  if (threads > kMaxThreads)
    throw std::invalid_argument("at most " + std::to_string(kMaxThreads) + " threads, got " + std::to_string(threads));
  if (threads == 0) threads = std::min(hardware_threads(), kMaxThreads);
  try {
    workers_.reserve(threads - 1);
    for (std::size_t i = 1; i < threads; ++i) workers_.emplace_back([this] { worker_loop(); });
  } catch (const std::system_error& e) {
    // The destructor does not run for a constructor that throws: stop and join the started
    // workers here, or destroying the condition variables they wait on would hang.
    stop_workers();
    throw std::system_error(e.code(), "cannot start thread " + std::to_string(workers_.size() + 1) + " of " +
                                          std::to_string(threads) + " (use fewer threads)");
  }
}

void ThreadPool::stop_workers() noexcept {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& worker : workers_)
    if (worker.joinable()) worker.join();
}

ThreadPool::~ThreadPool() { stop_workers(); }

void ThreadPool::work() {
  for (;;) {
    const std::size_t first = next_.fetch_add(chunk_, std::memory_order_relaxed);
    if (first >= count_) break;
    const std::size_t last = std::min(count_, first + chunk_);
    for (std::size_t i = first; i < last; ++i) {
      try {
        (*body_)(i);
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
    }
  }
  if (active_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
    // Notify under the lock, so a caller between its check and its wait cannot miss it.
    std::lock_guard lock(mutex_);
    done_.notify_all();
  }
}

void ThreadPool::worker_loop() {
  std::uint64_t seen = 0;
  for (;;) {
    auto ready = [&] {
      return stopping_.load(std::memory_order_acquire) || generation_.load(std::memory_order_acquire) != seen;
    };
    if (!spin_until(ready)) {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, ready);
    }
    if (stopping_.load(std::memory_order_acquire)) return;
    seen = generation_.load(std::memory_order_acquire);
    work();
  }
}

void ThreadPool::parallel_for(std::size_t count, const std::function<void(std::size_t)>& body, std::size_t chunk) {
  if (count == 0) return;
  if (workers_.empty() || count == 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    body_ = &body;
    count_ = count;
    // A few chunks per thread: few atomic operations, and still balanced when costs differ.
    chunk_ = chunk > 0 ? chunk : std::max<std::size_t>(1, count / (4 * size()));
    next_.store(0, std::memory_order_relaxed);
    active_.store(workers_.size() + 1, std::memory_order_relaxed);
    error_ = nullptr;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  work();
  auto finished = [&] { return active_.load(std::memory_order_acquire) == 0; };
  if (!spin_until(finished)) {
    std::unique_lock lock(mutex_);
    done_.wait(lock, finished);
  }
  std::lock_guard lock(mutex_);
  body_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace sextic
