#pragma once
// A buffer a hot path keeps (per thread, as a thread_local) from call to call: grown when too small
// and never cleared, for values written before they are read (on the paper's small problems an
// allocation at every call is a share of the work one can measure).

#include <cstddef>
#include <memory>
#include <span>

namespace sextic {

template <class T>
class Scratch {
 public:
  std::span<T> take(std::size_t count) {
    if (count > size_) {
      values_ = std::make_unique_for_overwrite<T[]>(count);
      size_ = count;
    }
    return {values_.get(), count};
  }

 private:
  std::unique_ptr<T[]> values_;
  std::size_t size_ = 0;
};

}  // namespace sextic
