// Tests of closures/sediment/mixture_eos.hpp: Tait when α_s = 0, zero pressure for uncompressed
// water at any α_s, continuity in both arguments. Tolerance kRel = 1e-12: the same formula in
// double, evaluated two ways.
#include "catch_compat.hpp"

#include <twophase_sph/closures/sediment/mixture_eos.hpp>
#include <twophase_sph/closures/tait.hpp>

#include <cmath>

namespace test_mixture_eos {  // a test group compiles its sources as one unit

namespace c = twophase_sph::closures;

TEST_CASE("mixture EOS reduces to Tait without sediment and is continuous", "[closures][eos]") {
  constexpr double kRel = 1e-12;
  const c::mixture_tait<double> mix({1000, 30, 7});
  const c::tait<double> tait({1000, 30, 7});
  for (double rho = 990; rho <= 1010; rho += 0.5)
    CHECK_THAT(mix.pressure(rho, 0), tps_test::WithinRel(tait.pressure(rho), kRel));
  for (double a = 0; a <= 0.6; a += 0.05) CHECK(std::abs(mix.pressure((1 - a) * 1000, a)) < 1e-9);
  // continuity: small changes of either argument change p little (Lipschitz bound from dp/dρ ≈ c0²)
  for (double a = 0.05; a <= 0.55; a += 0.1) {
    const double base = mix.pressure((1 - a) * 1000 * 1.001, a);
    CHECK(std::abs(mix.pressure((1 - a) * 1000 * 1.001 + 1e-6, a) - base) < 2 * 30 * 30 * 1e-6 / (1 - a));
    CHECK(std::abs(mix.pressure((1 - a) * 1000 * 1.001, a + 1e-9) - base) < 1e-2);
  }
  // the pressure follows the compression of the water itself: for an intrinsic water compression
  // ε the mixture pressure equals Tait's pressure of that water to first order in ε (relative
  // difference O(ε): tolerance 10 ε at ε = 1e-3)
  const double eps = 1e-3;
  for (double a = 0.1; a <= 0.6; a += 0.1)
    CHECK_THAT(mix.pressure((1 - a) * 1000 * (1 + eps), a),
               tps_test::WithinRel(tait.pressure(1000 * (1 + eps)), 10 * eps));
}

}  // namespace test_mixture_eos
