// Tests of neighbours/cell_order.hpp: Morton and linear keys are bijective on the grid, the
// Morton key interleaves bits (checked against a bit-by-bit reference written here), and keys
// computed on the device system equal those on the host.
#include "catch_compat.hpp"
#include "device_eval.hpp"

#include <twophase_sph/neighbours/cell_order.hpp>

#include <cstdint>
#include <set>
#include <vector>

namespace test_cell_order {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace nb = twophase_sph::neighbours;

namespace {
std::uint32_t morton_reference(const int* c, int dim) {
  std::uint32_t k = 0;
  for (int bit = 0; bit < (dim == 2 ? 16 : 10); ++bit)
    for (int d = 0; d < dim; ++d)
      if ((c[d] >> bit) & 1) k |= 1u << (bit * dim + d);
  return k;
}
template <int Dim, class Order>
struct key_of {
  int n[3];
  TWOPHASE_SPH_HOST_DEVICE std::uint32_t operator()(int i) const {
    tps::ivec<Dim> c;
    for (int d = 0; d < Dim; ++d) c[d] = (i * (7 + 3 * d)) % n[d];
    return Order::template key<Dim>(c, n);
  }
};
}  // namespace

TEST_CASE("Morton keys interleave bits and invert", "[neighbours][cell_order]") {
  const int n2[2] = {65536, 65536}, n3[3] = {1024, 1024, 1024};
  for (int t = 0; t < 2000; ++t) {
    const int c2[2] = {(t * 7919) % 65536, (t * 104729) % 65536};
    const int c3[3] = {(t * 7919) % 1024, (t * 104729) % 1024, (t * 31) % 1024};
    const tps::ivec<2> v2(c2[0], c2[1]);
    const tps::ivec<3> v3(c3[0], c3[1], c3[2]);
    CHECK(nb::morton_order::key<2>(v2, n2) == morton_reference(c2, 2));
    CHECK(nb::morton_order::key<3>(v3, n3) == morton_reference(c3, 3));
    CHECK(nb::morton_order::cell<2>(morton_reference(c2, 2), n2) == v2);
    CHECK(nb::morton_order::cell<3>(morton_reference(c3, 3), n3) == v3);
  }
  CHECK(nb::morton_order::fits(n3, 3));
  const int too_many[3] = {1025, 4, 4};
  CHECK_FALSE(nb::morton_order::fits(too_many, 3));
}

TEST_CASE("linear keys are row-major and bijective", "[neighbours][cell_order]") {
  const int n[3] = {5, 3, 4};
  std::set<std::uint32_t> keys;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 5; ++x) {
        const tps::ivec<3> c(x, y, z);
        const auto k = nb::linear_order::key<3>(c, n);
        CHECK(k == std::uint32_t(x + 5 * (y + 3 * z)));
        CHECK(nb::linear_order::cell<3>(k, n) == c);
        keys.insert(k);
      }
  CHECK(keys.size() == 60);
}

TEST_CASE("cell keys on the device system equal the host", "[neighbours][cell_order][device]") {
  std::vector<int> idx(4096);
  for (int i = 0; i < 4096; ++i) idx[i] = i;
  const key_of<3, nb::morton_order> m{{37, 41, 43}};
  const key_of<2, nb::linear_order> l{{37, 41, 1}};
  const auto dm = tps_test::device_map<std::uint32_t>(idx, m);
  const auto dl = tps_test::device_map<std::uint32_t>(idx, l);
  for (int i = 0; i < 4096; ++i) {
    CHECK(dm[i] == m(i));
    CHECK(dl[i] == l(i));
  }
}

}  // namespace test_cell_order
