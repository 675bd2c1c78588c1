/// \file scratch_pool.hpp
/// \brief A caching allocator for thrust's temporary storage (sorts, reductions, searches).
///
/// Without it every thrust::sort_by_key, transform_reduce or find_if on the CUDA system calls
/// cudaMalloc and cudaFree for its scratch space, and cudaFree waits for the whole device: at
/// small N (10^3 - 10^5 particles) those calls, not the kernels, set the cost of a step. A pool
/// keeps every block it has handed out and gives it back to the next request that fits, so after
/// the first step a run allocates nothing.
///
/// Each owner (a simulation, a cell list) holds its own pool: there is no global state. A copy of
/// a pool starts empty (blocks are never shared). Use it as `Space::policy(pool)`.
#pragma once

#include <thrust/memory.h>

#include <cstddef>
#include <map>
#include <mutex>
#include <new>

namespace twophase_sph::memory {

/// Caching allocator of raw bytes in the memory of `Space` (memory::device or memory::host).
///
/// \tparam Space a memory space with `static auto policy()` (the plain thrust policy used to
///               allocate and free the blocks).
/// Meets thrust's allocator requirements for `thrust::device(pool)` / `thrust::host(pool)`:
/// `value_type` char, `allocate(n)` and `deallocate(p, n)`. Thread-safe (the OpenMP system's sort
/// allocates from several threads at once).
template <class Space>
class scratch_pool {
 public:
  using value_type = char;

  scratch_pool() = default;
  scratch_pool(const scratch_pool&) {}
  scratch_pool& operator=(const scratch_pool&) { return *this; }
  ~scratch_pool() { release(); }

  /// A block of at least n bytes: the smallest free one that fits, else a new one.
  char* allocate(std::ptrdiff_t n) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t want = round_up(std::size_t(n > 0 ? n : 1));
    auto it = free_.lower_bound(want);
    if (it != free_.end() && it->first <= 2 * want) {
      char* p = it->second;
      used_.emplace(p, it->first);
      free_.erase(it);
      return p;
    }
    char* p = nullptr;
    try {
      p = fresh(want);
    } catch (const std::bad_alloc&) {
      release();  // give the cached blocks back and try once more
      p = fresh(want);
    }
    used_.emplace(p, want);
    bytes_ += want;
    return p;
  }

  /// Returns a block to the pool (kept for reuse, not freed).
  void deallocate(char* p, std::size_t) {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto it = used_.find(p);
    if (it == used_.end()) return;
    free_.emplace(it->second, p);
    used_.erase(it);
  }

  /// Bytes held (blocks in use and cached).
  std::size_t bytes() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return bytes_;
  }

 private:
  static std::size_t round_up(std::size_t n) {
    constexpr std::size_t granule = 512;
    return (n + granule - 1) / granule * granule;
  }
  static char* fresh(std::size_t n) { return thrust::raw_pointer_cast(thrust::malloc<char>(Space::policy(), n)); }
  void release() noexcept {
    for (auto& [size, p] : free_) {
      bytes_ -= size;
      try {
        thrust::free(Space::policy(), p);
      } catch (...) {  // freeing during shutdown of a failed device: nothing left to do
      }
    }
    free_.clear();
  }

  std::multimap<std::size_t, char*> free_;
  std::map<char*, std::size_t> used_;
  std::size_t bytes_ = 0;
  mutable std::mutex mutex_;
};

}  // namespace twophase_sph::memory
