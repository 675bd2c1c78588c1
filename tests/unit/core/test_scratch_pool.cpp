// Tests of core/scratch_pool.hpp: blocks are reused (after the first use a repeated request
// allocates nothing new), a request never gets a block smaller than asked, blocks in use are
// never handed out twice, a copy starts empty, and thrust's sort and reductions give the same
// results through the pool as without it on the configured device system.
#include "catch_compat.hpp"

#include <twophase_sph/core/execution.hpp>

#include <thrust/device_vector.h>
#include <thrust/reduce.h>
#include <thrust/sequence.h>
#include <thrust/sort.h>

#include <set>
#include <vector>

namespace test_scratch_pool {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;

TEST_CASE("scratch_pool reuses freed blocks and never hands out a block twice", "[core][scratch_pool]") {
  tps::memory::scratch_pool<tps::memory::device> pool;
  char* a = pool.allocate(1000);
  const std::size_t after_first = pool.bytes();
  CHECK(after_first >= 1000);
  pool.deallocate(a, 1000);
  char* b = pool.allocate(900);  // fits the freed block: no new memory
  CHECK(b == a);
  CHECK(pool.bytes() == after_first);
  char* c = pool.allocate(900);  // a is in use: a new block
  CHECK(c != b);
  CHECK(pool.bytes() > after_first);
  pool.deallocate(b, 900);
  pool.deallocate(c, 900);

  // many live blocks: all distinct
  std::vector<char*> live;
  std::set<char*> seen;
  for (int i = 1; i <= 20; ++i) {
    live.push_back(pool.allocate(i * 300));
    seen.insert(live.back());
  }
  CHECK(seen.size() == live.size());
  for (std::size_t i = 0; i < live.size(); ++i) pool.deallocate(live[i], (i + 1) * 300);
  const std::size_t held = pool.bytes();
  for (int i = 1; i <= 20; ++i) pool.deallocate(pool.allocate(i * 300), i * 300);
  CHECK(pool.bytes() == held);  // the same requests again: served from the cache

  const tps::memory::scratch_pool<tps::memory::device> copy(pool);
  CHECK(copy.bytes() == 0);
}

TEST_CASE("thrust through a scratch_pool gives the same sort and sum", "[core][scratch_pool]") {
  tps::memory::scratch_pool<tps::memory::device> pool;
  const int n = 100000;
  thrust::device_vector<unsigned> keys(n), values(n), keys2(n), values2(n);
  for (int round = 0; round < 3; ++round) {
    std::vector<unsigned> h(n);
    for (int i = 0; i < n; ++i) h[i] = unsigned((i * 2654435761u + unsigned(round)) % 1000u);
    thrust::copy(h.begin(), h.end(), keys.begin());
    keys2 = keys;
    thrust::sequence(values.begin(), values.end());
    values2 = values;
    thrust::sort_by_key(tps::memory::device::policy(pool), keys.begin(), keys.end(), values.begin());
    thrust::stable_sort_by_key(keys2.begin(), keys2.end(), values2.begin());
    CHECK(keys == keys2);
    const unsigned long long s1 = thrust::reduce(tps::memory::device::policy(pool), keys.begin(), keys.end(), 0ull);
    const unsigned long long s2 = thrust::reduce(keys2.begin(), keys2.end(), 0ull);
    CHECK(s1 == s2);
  }
  CHECK(pool.bytes() > 0);  // the sort took its scratch from the pool
}

}  // namespace test_scratch_pool
