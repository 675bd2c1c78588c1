// Tests of closures/sediment/sediment_pressure.hpp: p_s is zero below α_*, continuous and
// increasing above; the collision term grows with the shear rate; ν_s is floored and capped.
#include "catch_compat.hpp"

#include <twophase_sph/closures/sediment/sediment_pressure.hpp>

#include <cmath>

namespace test_sediment_pressure {  // a test group compiles its sources as one unit

namespace c = twophase_sph::closures;

namespace {
/// The context a two-phase simulation of natural sand in water hands to its closures.
const c::two_phase_context<double> kSand{{0.01}, 2650, 1000, 9.81};
}  // namespace

TEST_CASE("contact pressure: zero below onset, continuous, increasing", "[closures][sediment_pressure]") {
  const c::contact_pressure<double> p({}, kSand);
  for (double a = 0; a <= p.prm.alpha_low; a += 0.01) CHECK(p.pressure(a, 1.0) == 0.0);
  // continuity: over each step Δα the increase is bounded by Δα times the law's slope at the
  // step's upper end (p_s is convex and increasing, so the slope there is the largest on the
  // step); dp/dα = p (r/(α − α_*) + s/(α^* − α)) where the denominator is not floored, and
  // p r/(α − α_*) where it is. A jump at the onset or at the floor would exceed the bound.
  auto slope = [&](double a) {
    const double v = p.pressure(a, 0.0), d = p.prm.alpha_max - a;
    return v * (p.prm.r / (a - p.prm.alpha_low) + (d > p.prm.contact_floor ? p.prm.s / d : 0.0));
  };
  const double step = 1e-4;
  double last = 0;
  for (double a = p.prm.alpha_low + step; a < 0.7; a += step) {
    const double v = p.pressure(a, 0.0);
    CHECK(v >= last);                                         // increasing
    CHECK(v - last <= step * slope(a) * (1 + 1e-9) + 1e-12);  // continuous
    last = v;
  }
  CHECK(std::isfinite(p.pressure(p.prm.alpha_max, 0.0)));  // the floor keeps α^* finite
  CHECK(std::isfinite(p.pressure(0.9, 0.0)));
}

TEST_CASE("collision term and friction viscosity", "[closures][sediment_pressure]") {
  const c::contact_and_collision_pressure<double> p({}, kSand);
  CHECK(p.pressure(0.3, 0.0) == 0.0);
  CHECK(p.pressure(0.3, 10.0) > p.pressure(0.3, 1.0));
  CHECK(p.pressure(0.55, 1.0) > p.contact(0.55));
  // ν_s = η p_s / (ρ_s |S|): floored strain, capped viscosity
  CHECK_THAT(p.viscosity(100.0, 2.0), tps_test::WithinRel(0.5 * 100 / (2650 * 2.0), 1e-14));
  CHECK(p.viscosity(100.0, 0.0) == p.prm.nu_max);
  CHECK(p.viscosity(1e-9, 0.0) == 0.5 * 1e-9 / (2650 * 1e-4));
}

}  // namespace test_sediment_pressure
