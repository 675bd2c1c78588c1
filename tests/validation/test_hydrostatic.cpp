// Validation: water at rest in a tank (2D in CI, 3D in the `full` label), dynamic boundaries.
//
// After the start-up transient (the lattice relaxes against the walls), over the last second:
// - pressure: fluid particles binned by height; the time- and bin-averaged pressure matches
//   ρ0 g (H_s − z), with H_s the measured free-surface level (top particle + dx/2), within
//   kPressureTol = 2 % of ρ0 g H plus ρ0 g dx: the free surface is defined only to ±dx/2 and
//   the kernel average smears pressure over ±h; 2 % is the density noise of a weakly-compressible
//   fluid at c0 = 10 √(gH) (Mach² ≈ 1 %) doubled.
// - level: the free surface stays within kLevelTol = dx of its initial height (the lattice may
//   settle by less than a spacing against the dynamic boundary).
// - kinetic energy: decays; the last-second mean is below kEnergyTol = 1e-4 of m g H (the
//   potential-energy scale), and below the start-up peak.
// - containment: the health check stops the run if any particle leaves the domain; in addition
//   no fluid particle may cross a wall (x, z inside the tank).
#include "catch_compat.hpp"

#include <twophase_sph/physics/single_phase.hpp>
#include <twophase_sph/scenes/tank_scenes.hpp>
#include <twophase_sph/simulation.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace test_hydrostatic {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;

namespace {
constexpr double kPressureTol = 0.02, kLevelTol = 1.0, kEnergyTol = 1e-4;

template <int Dim>
void hydrostatic(double t_end, double H, int layers_per_h) {
  using physics = tps::single_phase<>;
  using sim_t = tps::simulation<Dim, double, physics>;
  const double g = 9.81, rho0 = 1000, dx = H / layers_per_h;
  tps::scenes::tank_geometry<double> geo;
  geo.dx = dx;
  geo.tank_length = geo.water_length = 2 * H;
  geo.tank_width = H;
  geo.water_height = H, geo.tank_height = 1.5 * H;
  typename sim_t::parameters p;
  p.eos.c0 = 10 * std::sqrt(g * H);
  sim_t sim(tps::scenes::water_column_in_tank<Dim, double>(geo), p);

  const int bins = 5;
  std::vector<double> p_sum(bins, 0), z_sum(bins, 0), top_sum(1, 0);
  std::vector<long> p_count(bins, 0);
  long samples = 0;
  double ke_peak = 0, ke_late = 0, fluid_mass = 0;
  double next = 0;
  bool crossed = false;
  sim.run_until(t_end, [&](const sim_t& s) {
    const auto o = s.observe();
    fluid_mass = o.mass;
    if (s.time() < t_end - 1.0) {
      ke_peak = std::max(ke_peak, o.kinetic_energy);
      return;
    }
    if (s.time() < next) return;
    next = s.time() + 0.05;
    ++samples;
    ke_late += o.kinetic_energy;
    const auto hs = s.host_copy();
    double top = -1e30;
    for (int i = 0; i < hs.size(); ++i) {
      if (hs.template component<f::kind>()[i] != 0) continue;
      const double z = hs.template component<f::position>(Dim - 1)[i], x = hs.template component<f::position>(0)[i];
      top = std::max(top, z);
      crossed = crossed || x < 0 || x > geo.tank_length || z < 0;
      const int b = std::clamp(int(z / H * bins), 0, bins - 1);
      p_sum[b] += hs.template component<f::pressure>()[i];
      z_sum[b] += z;
      ++p_count[b];
    }
    top_sum[0] += top;
  });
  REQUIRE(samples > 5);
  const double level = top_sum[0] / samples + 0.5 * dx;
  INFO("measured free surface " << level << " m, initial " << H << " m");
  CHECK(std::abs(level - H) <= kLevelTol * dx);
  for (int b = 0; b < bins; ++b) {
    if (p_count[b] == 0) continue;
    const double p_mean = p_sum[b] / p_count[b], z_mean = z_sum[b] / p_count[b];
    const double p_exact = rho0 * g * (level - z_mean);
    INFO("bin " << b << ": z = " << z_mean << ", p = " << p_mean << ", rho g (H - z) = " << p_exact);
    CHECK(std::abs(p_mean - p_exact) <= kPressureTol * rho0 * g * H + rho0 * g * dx);
  }
  ke_late /= samples;
  const double mgh = fluid_mass * g * H;
  INFO("kinetic energy: start-up peak " << ke_peak << ", last-second mean " << ke_late << ", m g H " << mgh);
  CHECK(ke_late < kEnergyTol * mgh);
  CHECK(ke_late < ke_peak);
  CHECK_FALSE(crossed);
}
}  // namespace

TEST_CASE("hydrostatic tank 2D (3 s)", "[validation][hydrostatic]") { hydrostatic<2>(3.0, 0.5, 20); }
TEST_CASE("hydrostatic tank 2D, 20 s", "[validation][hydrostatic][full]") { hydrostatic<2>(20.0, 0.5, 30); }
TEST_CASE("hydrostatic tank 3D, 20 s", "[validation][hydrostatic][full]") { hydrostatic<3>(20.0, 0.3, 12); }

}  // namespace test_hydrostatic
