// Tests of core/particle_selection.hpp: a pass over a range or an index list visits exactly
// those particles once, and the parts of a selection (the interior work of an overlapped
// evaluation, split between progress calls) cover it exactly, in order, without overlap.
// No tolerances: integer bookkeeping.
#include "catch_compat.hpp"

#include <twophase_sph/core/execution.hpp>
#include <twophase_sph/core/particle_selection.hpp>

#include <thrust/device_vector.h>
#include <thrust/host_vector.h>

#include <cstdint>
#include <vector>

namespace test_particle_selection {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;

namespace {
struct count_visit {
  int* visits;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int i) const { visits[i] += 1; }
};
thrust::host_vector<int> visits_of(const tps::particle_selection& s, thrust::device_vector<std::uint32_t>* list,
                                   int n) {
  thrust::device_vector<int> visits(std::size_t(n), 0);
  tps::particle_selection sel = s;
  if (list) sel.index = thrust::raw_pointer_cast(list->data());
  tps::for_each_selected(tps::memory::device::policy(), sel, count_visit{thrust::raw_pointer_cast(visits.data())});
  tps::check_device("for_each_selected");
  return thrust::host_vector<int>(visits);
}
}  // namespace

TEST_CASE("a selection visits its particles once each", "[core][particle_selection]") {
  const int n = 1000;
  SECTION("a range") {
    const auto v = visits_of(tps::particle_selection::range(100, 250), nullptr, n);
    for (int i = 0; i < n; ++i) CHECK(v[std::size_t(i)] == (i >= 100 && i < 350 ? 1 : 0));
  }
  SECTION("an index list") {
    std::vector<std::uint32_t> idx;
    for (int i = 3; i < n; i += 7) idx.push_back(std::uint32_t(i));
    thrust::device_vector<std::uint32_t> list(idx.begin(), idx.end());
    const auto v = visits_of(tps::particle_selection::list(nullptr, int(idx.size())), &list, n);
    for (int i = 0; i < n; ++i) CHECK(v[std::size_t(i)] == (i % 7 == 3 ? 1 : 0));
  }
  SECTION("an empty selection visits nothing") {
    const auto v = visits_of(tps::particle_selection::range(5, 0), nullptr, n);
    for (int i = 0; i < n; ++i) CHECK(v[std::size_t(i)] == 0);
  }
}

TEST_CASE("the parts of a selection cover it exactly and in order", "[core][particle_selection]") {
  for (int count : {0, 1, 3, 4, 5, 1001}) {
    for (int parts : {1, 2, 4, 7}) {
      INFO("count " << count << ", parts " << parts);
      const auto whole = tps::particle_selection::range(10, count);
      int next = 10, total = 0;
      for (int k = 0; k < parts; ++k) {
        const auto p = whole.part(k, parts);
        CHECK(p.index == nullptr);
        CHECK(p.first == next);
        CHECK(p.count >= count / parts);
        CHECK(p.count <= count / parts + 1);
        next += p.count;
        total += p.count;
      }
      CHECK(total == count);
      const std::vector<std::uint32_t> storage(std::size_t(count) + 1, 0u);
      const std::uint32_t* dummy = storage.data();
      const auto listed = tps::particle_selection::list(dummy, count);
      long offset = 0;
      for (int k = 0; k < parts; ++k) {
        const auto p = listed.part(k, parts);
        CHECK(p.index == dummy + offset);
        offset += p.count;
      }
      CHECK(offset == count);
    }
  }
}

}  // namespace test_particle_selection
