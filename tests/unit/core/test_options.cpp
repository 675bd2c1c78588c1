// Tests of core/options.hpp and configuration.hpp: valid option lists pick the named policies
// in any order and fall back to the documented defaults. Invalid lists are in tests/compile_fail.
#include "catch_compat.hpp"

#include <twophase_sph/configuration.hpp>
#include <twophase_sph/kernels/kernels.hpp>

#include <type_traits>

namespace test_options {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace k = twophase_sph::kernels;
namespace nb = twophase_sph::neighbours;

TEST_CASE("configuration defaults", "[core][options]") {
  using c = tps::configuration<>;
  STATIC_REQUIRE(std::is_same_v<c::kernel<2, float>, k::wendland_c2<2, float>>);
  STATIC_REQUIRE(std::is_same_v<c::kernel<3, double>, k::wendland_c2<3, double>>);
  STATIC_REQUIRE(std::is_same_v<c::cell_order, nb::linear_order>);
}

TEST_CASE("named options are picked in any order", "[core][options]") {
  using a = tps::configuration<tps::kernel<k::quintic_spline>, tps::cell_order<nb::linear_order>>;
  using b = tps::configuration<tps::cell_order<nb::linear_order>, tps::kernel<k::quintic_spline>>;
  using c = tps::configuration<tps::kernel<k::cubic_spline>>;
  STATIC_REQUIRE(std::is_same_v<a::kernel<3, float>, k::quintic_spline<3, float>>);
  STATIC_REQUIRE(std::is_same_v<b::kernel<3, float>, k::quintic_spline<3, float>>);
  STATIC_REQUIRE(std::is_same_v<a::cell_order, nb::linear_order>);
  STATIC_REQUIRE(std::is_same_v<b::cell_order, nb::linear_order>);
  STATIC_REQUIRE(std::is_same_v<c::kernel<2, double>, k::cubic_spline<2, double>>);
  STATIC_REQUIRE(std::is_same_v<c::cell_order, nb::linear_order>);
}

TEST_CASE("option machinery", "[core][options]") {
  STATIC_REQUIRE(tps::is_option_v<tps::kernel<k::wendland_c4>>);
  STATIC_REQUIRE_FALSE(tps::is_option_v<int>);
  STATIC_REQUIRE(tps::count_option_v<tps::kernel_key, tps::kernel<k::wendland_c4>, tps::cell_order<nb::linear_order>> ==
                 1);
  STATIC_REQUIRE(std::is_same_v<tps::option_value_t<tps::cell_order_key, void>, void>);
  STATIC_REQUIRE(tps::check_options<tps::option_keys<tps::kernel_key>, tps::kernel<k::wendland_c4>>());
}

}  // namespace test_options
