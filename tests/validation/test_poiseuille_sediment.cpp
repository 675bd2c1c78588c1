// Validation: plane Poiseuille flow carrying neutrally buoyant sediment (docs/validation.md):
// the periodic channel of test_poiseuille_2d.cpp filled with a uniform suspension, α_s = 0.2,
// ρ_s = ρ_f, 20 µm grains (Stokes drag γ0 = 18 μ/d², relaxation time 2e-5 s), laminar Morris
// water viscosity ν_f, no sediment pressure. Against the series solution with the effective
// viscosity the model implies: summing the two momentum equations (weights α_fρ_f and α_sρ_s)
// the drag cancels and only the water carries viscous stress, so
//   ρ_m du/dt = ρ_m F + α_fρ_f ν_f ∂²u/∂z²,   ν_e = α_fρ_f ν_f / ρ_m = (1 − α_s) ν_f
// (the known artefact of a two-fluid model without a suspension viscosity).
// Tolerance: as the single-phase test, (1/κ − 1) + dx/L of the centre-line speed (lattice factor
// of the viscous operator, no-slip plane within ±dx/4). Also asserted: α_s stays uniform within
// kAlphaTol = 1e-6 (no slip, no flux: only round-off and the noise-level slip of the pressure
// field), the sediment moves with the water within the same profile tolerance, Σ V_s conserved
// to kVolumeTol = 1e-12, and the flow with ν_f instead of ν_e is farther from the data (the
// test can tell the effective viscosity apart).
#include "catch_compat.hpp"

#include <twophase_sph/reference/poiseuille_series.hpp>
#include <twophase_sph/scenes/tank_scenes.hpp>
#include <twophase_sph/two_phase_simulation.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

namespace test_poiseuille_sediment {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace f = twophase_sph::fields;

namespace {
constexpr double kAlphaTol = 1e-6, kVolumeTol = 1e-12;
using tps::reference::poiseuille_velocity;

void poiseuille_with_sediment(const std::vector<double>& checks) {
  using physics = tps::two_phase<tps::viscosity<tps::closures::laminar_morris>>;
  using sim_t = tps::simulation<2, double, physics>;
  const double L = 1e-3, nu = 1e-6, F = 1e-4, rows = 20, dx = L / rows, alpha = 0.2, rho = 1000;
  const double nu_e = (1 - alpha) * nu, u_max = F * L * L / (8 * nu_e);
  const tps::kernels::wendland_c2<2, double> kernel(1.3 * dx);
  double lap = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const double x = i * dx, z = j * dx, r2 = x * x + z * z, h = kernel.h();
      if (r2 == 0) continue;
      lap += -2 * dx * dx * z * z * kernel.grad_factor(std::sqrt(r2)) * r2 / (r2 + 0.01 * h * h);
    }
  const double kappa = lap / 2, kProfileTol = (1 / kappa - 1) + dx / L;
  auto scene = tps::scenes::poiseuille_channel_2d<double>(L, 10 * dx, dx);
  scene.sediment_fraction.assign(scene.position.size(), 0.0);
  for (std::size_t i = 0; i < scene.position.size(); ++i)
    if (scene.kind[i] == std::uint8_t(f::particle_kind::fluid)) scene.sediment_fraction[i] = alpha;
  sim_t::parameters p;
  p.viscosity.nu = nu;
  p.rho_s = rho;
  p.drag.gamma0 = tps::closures::stokes_drag_coefficient(2e-5);
  p.body_force = tps::vec<2, double>(F, 0);
  p.eos.c0 = 10 * u_max * 100;
  sim_t sim(scene, p);
  const double v0 = sim.observe().sediment_volume;
  double drift = 0;
  for (double t_check : checks) {
    sim.run_until(t_check,
                  [&](const sim_t& s) { drift = std::max(drift, std::abs(s.observe().sediment_volume / v0 - 1)); });
    const auto h = sim.host_copy();
    double worst = 0, worst_nu_f = 0, worst_s = 0, worst_alpha = 0;
    for (int i = 0; i < h.size(); ++i) {
      if (h.component<f::kind>()[i] != 0) continue;
      const double z = h.component<f::position>(1)[i], u = h.component<f::velocity>(0)[i];
      const double us = h.component<f::sediment_velocity>(0)[i], exact = poiseuille_velocity(z, sim.time(), L, nu_e, F);
      worst = std::max(worst, std::abs(u - exact));
      worst_s = std::max(worst_s, std::abs(us - exact));
      worst_nu_f = std::max(worst_nu_f, std::abs(u - poiseuille_velocity(z, sim.time(), L, nu, F)));
      worst_alpha = std::max(worst_alpha, std::abs(h.component<f::sediment_fraction>()[i] - alpha));
    }
    std::printf(
        "sediment Poiseuille t=%.3f s: worst |u_f - u_e| %.4f, |u_s - u_e| %.4f, |u_f - u(nu_f)| %.4f of u_max; "
        "max |alpha - 0.2| %.1e; tolerance %.4f\n",
        sim.time(), worst / u_max, worst_s / u_max, worst_nu_f / u_max, worst_alpha, kProfileTol);
    CHECK(worst <= kProfileTol * u_max);
    CHECK(worst_s <= kProfileTol * u_max);
    CHECK(worst_alpha <= kAlphaTol);
    if (t_check >= 0.2) CHECK(worst_nu_f > worst);
  }
  CHECK(drift <= kVolumeTol);
}
}  // namespace

TEST_CASE("Poiseuille flow with neutrally buoyant sediment against the series solution (nu_e = (1 - alpha) nu)",
          "[validation][two_phase][poiseuille]") {
  poiseuille_with_sediment({0.05, 0.2});
}

TEST_CASE("Poiseuille flow with neutrally buoyant sediment, to steady state",
          "[validation][two_phase][poiseuille][full]") {
  poiseuille_with_sediment({0.05, 0.2, 1.0});
}

}  // namespace test_poiseuille_sediment
