// Tests of closures/sediment/hindered_settling.hpp: a uniform suspension in still water reaches
// the hindered terminal slip the drag is built for (drag γ α_s w balances the buoyant weight
// α_s α_f (ρ_s − ρ_f) g to round-off), the dilute limit is (ρ_s − ρ_f) g / ω_s, and the grain-size
// formulas reproduce a reference table computed with both formulas (rounded there to 0.1 mm/s,
// so kTableTol = 0.05 mm/s).
#include "catch_compat.hpp"

#include <twophase_sph/closures/sediment/hindered_settling.hpp>

namespace test_hindered_settling {  // a test group compiles its sources as one unit

namespace c = twophase_sph::closures;

TEST_CASE("hindered drag gives the hindered terminal slip", "[closures][drag]") {
  const c::hindered_settling_drag<double> drag({.omega_s = 0.0193},
                                               c::two_phase_context<double>{{0.01}, 2650, 1000, 9.81});
  const double buoyant = (drag.rho_s - drag.rho_f) * drag.g;
  CHECK_THAT(drag.gamma(0.0), tps_test::WithinRel(buoyant / drag.prm.omega_s, 1e-14));
  for (double a = 0.01; a < 0.6; a += 0.02) {
    const double w = drag.terminal_slip(a);
    CHECK_THAT(drag.gamma(a) * a * w, tps_test::WithinRel(a * (1 - a) * buoyant, 1e-12));
    CHECK(w < drag.prm.omega_s);
  }
  CHECK(drag.gamma(-0.1) == drag.gamma(0.0));  // clamped
}

TEST_CASE("settling velocity formulas reproduce the reference table", "[closures][drag]") {
  constexpr double kTableTol = 0.5e-4;
  const double d[] = {0.05e-3, 0.1e-3, 0.2e-3, 0.5e-3, 1e-3};
  const double cheng[] = {0.0016, 0.0061, 0.0193, 0.0607, 0.1114}, zhang[] = {0.0016, 0.0062, 0.0219, 0.0701, 0.1196};
  for (int i = 0; i < 5; ++i) {
    CHECK_THAT(c::settling_velocity_cheng(d[i], 2650), tps_test::WithinAbs(cheng[i], kTableTol));
    CHECK_THAT(c::settling_velocity_zhang(d[i], 2650), tps_test::WithinAbs(zhang[i], kTableTol));
  }
  CHECK_THROWS_AS(c::settling_velocity_cheng(-1, 2650), std::invalid_argument);
  CHECK_THROWS_AS(c::settling_velocity_zhang(1e-4, 900), std::invalid_argument);
}

}  // namespace test_hindered_settling
