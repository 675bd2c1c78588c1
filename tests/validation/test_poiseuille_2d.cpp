// Validation: plane Poiseuille flow started from rest (periodic channel along x, dynamic wall
// layers at z < 0 and z > L, body force F, laminar Morris viscosity) against the transient
// series solution (Morris, Fox & Zhu 1997; sign as in tests/data/README.md):
//   u(z, t) = F/(2ν) z (L − z) − Σ_n 4 F L² / (ν π³ (2n+1)³) sin((2n+1) π z / L) e^{−(2n+1)² π² ν t / L²}
// Checks the viscous operator, the no-slip walls (Morris's extrapolated wall velocity) and the
// periodic wrap. Tolerance, as a fraction of the centre-line speed F L²/(8ν), is the sum of
// - the lattice error of the viscous operator: on the initial lattice, Morris's operator applied
//   to z² gives 2κ instead of 2 (κ computed below from the kernel; 0.963 for Wendland C2 at
//   h/dx 1.3, from the lattice sum and the 0.01 h² regularisation), so the discrete flow is
//   faster by 1/κ − 1 (3.9 %);
// - the placement of the no-slip plane, within ±dx/4 of the mid-plane between the last fluid
//   and the first wall row: shifting both walls by dx/4 changes the profile by about dx/L of
//   its maximum (5 % at L/dx = 20).
#include "catch_compat.hpp"

#include <twophase_sph/physics/single_phase.hpp>
#include <twophase_sph/reference/poiseuille_series.hpp>
#include <twophase_sph/scenes/tank_scenes.hpp>
#include <twophase_sph/simulation.hpp>

#include <cmath>
#include <vector>

namespace test_poiseuille_2d {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;

TEST_CASE("2D Poiseuille flow from rest against the series solution", "[validation][poiseuille]") {
  using physics = tps::single_phase<tps::viscosity<tps::closures::laminar_morris>,
                                    tps::density_diffusion<tps::closures::no_density_diffusion>>;
  using sim_t = tps::simulation<2, double, physics>;
  const double L = 1e-3, nu = 1e-6, F = 1e-4, rows = 20, dx = L / rows;
  const double u_max = F * L * L / (8 * nu);
  // κ: Morris's operator applied to f = z² at a lattice point, over the lattice neighbours.
  const tps::kernels::wendland_c2<2, double> kernel(1.3 * dx);
  double lap = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const double x = i * dx, z = j * dx, r2 = x * x + z * z, h = kernel.h();
      if (r2 == 0) continue;
      lap += -2 * dx * dx * z * z * kernel.grad_factor(std::sqrt(r2)) * r2 / (r2 + 0.01 * h * h);
    }
  const double kappa = lap / 2;
  const double kProfileTol = (1 / kappa - 1) + dx / L;
  INFO("lattice viscosity factor kappa = " << kappa << ", tolerance " << kProfileTol << " of u_max");
  CHECK(kappa > 0.9);
  sim_t::parameters p;
  p.viscosity.nu = nu;
  p.body_force = tps::vec<2, double>(F, 0);
  p.eos.c0 = 10 * u_max * 100;  // Mach 1e-3: compressibility far below the tolerance
  sim_t sim(tps::scenes::poiseuille_channel_2d<double>(L, 10 * dx, dx), p);
  for (double t_check : {0.05, 0.2, 1.0}) {
    sim.run_until(t_check);
    const auto h = sim.host_copy();
    double worst = 0;
    int n = 0;
    for (int i = 0; i < h.size(); ++i) {
      if (h.component<f::kind>()[i] != 0) continue;
      const double z = h.component<f::position>(1)[i], u = h.component<f::velocity>(0)[i];
      worst = std::max(worst, std::abs(u - tps::reference::poiseuille_velocity(z, sim.time(), L, nu, F)));
      CHECK(std::abs(h.component<f::velocity>(1)[i]) <= kProfileTol * u_max);  // no cross-flow
      ++n;
    }
    INFO("t = " << sim.time() << " s: worst |u - u_exact| = " << worst / u_max << " of u_max over " << n
                << " particles");
    CHECK(worst <= kProfileTol * u_max);
  }
}

}  // namespace test_poiseuille_2d
