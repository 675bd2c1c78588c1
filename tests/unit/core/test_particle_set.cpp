// Tests of core/particle_set.hpp and core/particle_view.hpp: only the listed fields are stored,
// views are trivially copyable and reach the same memory on the device (a const set's view is
// read-only), reorder applies one gather permutation to every field, copies between memory
// spaces keep every value.
#include "catch_compat.hpp"

#include <twophase_sph/core/particle_set.hpp>

#include <thrust/for_each.h>
#include <thrust/iterator/counting_iterator.h>

#include <type_traits>
#include <utility>

namespace test_particle_set {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;

namespace {
using water_fields = tps::field_list<f::position, f::velocity, f::density, f::id>;

template <class View>
struct write_through_view {
  View v;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int i) const {
    auto x = tps::load<f::position>(v, i);
    tps::store<f::velocity>(v, i, x * 2);
    tps::ref<f::density>(v, i) = x[0] + x[1];
  }
};
}  // namespace

TEST_CASE("particle_set stores exactly the fields it lists", "[core][particle_set]") {
  using set2 = tps::particle_set<2, float, water_fields>;
  using set3 = tps::particle_set<3, double, tps::field_list<f::position>>;
  // 2D float: position 2×4 + velocity 2×4 + density 4 + id 4
  STATIC_REQUIRE(set2::field_bytes_per_particle() == 24);
  STATIC_REQUIRE(set3::field_bytes_per_particle() == 24);
  STATIC_REQUIRE(std::is_trivially_copyable_v<set2::view_type>);
  STATIC_REQUIRE(std::is_trivially_copyable_v<set3::view_type>);
  STATIC_REQUIRE(std::is_trivially_copyable_v<set2::const_view_type>);
  // a const set gives a read-only view: pointers to const, to the same memory
  STATIC_REQUIRE(std::is_same_v<decltype(std::declval<const set2&>().view()), set2::const_view_type>);
  STATIC_REQUIRE(std::is_same_v<decltype(std::declval<set2::const_view_type>().data<f::density>()), const float*>);
  STATIC_REQUIRE(std::is_same_v<decltype(std::declval<set2::view_type>().data<f::density>()), float*>);
  set2 s(1000);
  CHECK(std::as_const(s).view().data<f::velocity>(1) == s.view().data<f::velocity>(1));
  CHECK(std::as_const(s).view().size == 1000);
  CHECK(s.size() == 1000);
  // fields + the 8-byte reorder scratch (allocated at the first reorder only)
  CHECK(s.memory_bytes() == 1000 * 24);
  CHECK_THROWS_AS(s.resize(-1), std::invalid_argument);
  CHECK_THROWS_AS(s.component<f::velocity>(2), std::out_of_range);
}

TEST_CASE("views reach the same memory on the device system", "[core][particle_view][device]") {
  tps::particle_set<3, double, water_fields, tps::memory::host> host(257);
  for (int i = 0; i < 257; ++i)
    for (int d = 0; d < 3; ++d) host.component<f::position>(d)[i] = i + 0.25 * d;
  tps::particle_set<3, double, water_fields> dev(host);
  auto v = dev.view();
  CHECK(v.size == 257);
  thrust::for_each(thrust::device, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(257),
                   write_through_view<decltype(v)>{v});
  tps::check_device("write_through_view");
  host.assign(dev);
  for (int i = 0; i < 257; ++i) {
    for (int d = 0; d < 3; ++d) CHECK(host.component<f::velocity>(d)[i] == 2 * (i + 0.25 * d));
    CHECK(host.component<f::density>()[i] == (i + 0.0) + (i + 0.25));
  }
}

TEST_CASE("reorder applies one gather permutation to every field", "[core][particle_set]") {
  const int n = 1000;
  tps::particle_set<2, float, water_fields, tps::memory::host> host(n);
  thrust::host_vector<std::uint32_t> perm(n);
  for (int i = 0; i < n; ++i) {
    perm[i] = std::uint32_t((i * 379) % n);  // 379 is prime to 1000: a permutation
    host.component<f::position>(0)[i] = float(i);
    host.component<f::position>(1)[i] = float(-i);
    host.component<f::velocity>(1)[i] = float(3 * i);
    host.component<f::density>()[i] = float(1000 + i);
    host.component<f::id>()[i] = std::uint32_t(i);
  }
  tps::particle_set<2, float, water_fields> dev(host);
  const thrust::device_vector<std::uint32_t> d_perm(perm);
  dev.reorder(d_perm);
  const tps::particle_set<2, float, water_fields, tps::memory::host> out(dev);
  for (int i = 0; i < n; ++i) {
    const std::uint32_t k = perm[i];
    CHECK(out.component<f::id>()[i] == k);
    CHECK(out.component<f::position>(0)[i] == float(k));
    CHECK(out.component<f::position>(1)[i] == -float(k));
    CHECK(out.component<f::velocity>(1)[i] == float(3 * k));
    CHECK(out.component<f::density>()[i] == float(1000 + k));
  }
  const thrust::device_vector<std::uint32_t> wrong(n - 1);
  CHECK_THROWS_AS(dev.reorder(wrong), std::invalid_argument);
}

TEST_CASE("field lists merge without duplicates", "[core][fields]") {
  using a = tps::field_list<f::position, f::density>;
  using b = tps::field_list<f::density, f::velocity>;
  STATIC_REQUIRE(std::is_same_v<tps::merge_fields_t<a, b>, tps::field_list<f::position, f::density, f::velocity>>);
  STATIC_REQUIRE(tps::fields_are_unique<tps::merge_fields_t<a, b>>::value);
  STATIC_REQUIRE_FALSE(tps::fields_are_unique<tps::field_list<f::id, f::mass, f::id>>::value);
  STATIC_REQUIRE(tps::has_field_v<f::velocity, b>);
  STATIC_REQUIRE_FALSE(tps::has_field_v<f::velocity, a>);
  STATIC_REQUIRE(tps::extent_v<f::velocity, 3> == 3);
  STATIC_REQUIRE(tps::extent_v<f::kind, 3> == 1);
}

}  // namespace test_particle_set
