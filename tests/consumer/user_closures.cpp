// Downstream program: a drag law and a sediment pressure of the user's own (each in its own file
// here, no edit of the installed library) plugged into tps::two_phase, run on a short settling
// column of a uniform suspension, α_s = kAlpha0 everywhere below the free surface.
//
// Check: in the dilute interior the measured slip u_s − u_f (mean over the particles between
// kInteriorLow and kInteriorHigh) equals −w(α_s) of the user's law,
//   w(α_s) = ω_s (1 − α_s)^(n − 1), n from Rowe's correlation (rowe_richardson_zaki_drag.hpp),
// at the measured mean α_s, within kSlipTol.
//
// Tolerance. At terminal slip the sediment momentum balance reads γ w = (ρ_s − ρ_f) g α_f (exact
// for the mixture's hydrostatic pressure gradient ∂p/∂z = −ρ_m g); an error ε in the SPH pressure
// gradient changes the slip by δw/w = ε / (α_f (ρ_s − ρ_f) g). The gradient Σ_b V_b (p_a + p_b) ∇W
// of a linear field on the lattice is exact up to the lattice sum of the kernel's first moment,
// about 1 % for Wendland C2 at h/dx = 1.3 (the Shepard-sum deviation of main.cpp); allowing
// kGradientTol = 2 % of ρ_m g for it and for the acoustic transients of the weakly compressible
// column gives kSlipTol = kGradientTol ρ_m / (α_f (ρ_s − ρ_f)) ≈ 1.6 %. The drag has relaxed to
// its terminal slip (relaxation time ρ_s/γ ≈ 3 ms) a few hundred times over by kEndTime.
// The test would not pass with the library's default drag: its slip (n = 2.65) differs from the
// user's law by more than kDiscrimination × kSlipTol, which is checked too.
#include "power_law_contact_pressure.hpp"
#include "rowe_richardson_zaki_drag.hpp"

#include <twophase_sph/scenes/sediment_scenes.hpp>
#include <twophase_sph/two_phase_simulation.hpp>

#include <cmath>
#include <cstdio>

namespace tps = twophase_sph;
namespace f = tps::fields;

namespace {
constexpr double kAlpha0 = 0.1, kRhoF = 1000, kRhoS = 2650, kG = 9.81;
constexpr double kInteriorLow = 0.1, kInteriorHigh = 0.35;  // m: clear of the bottom wall and the surface
constexpr double kEndTime = 0.1;                            // s
constexpr double kGradientTol = 0.02, kDiscrimination = 3;
}  // namespace

int main() {
  using physics = tps::two_phase<tps::drag<user::rowe_richardson_zaki_drag>,
                                 tps::sediment_pressure<user::power_law_contact_pressure>>;
  using sim_t = tps::simulation<2, double, physics>;

  tps::scenes::settling_column_geometry g;
  g.dx = 0.01, g.height = 0.5, g.width_cells = 8, g.rho_f0 = kRhoF, g.rho_s = kRhoS, g.gravity = kG;
  auto scene = tps::scenes::settling_column_2d<double>(g);
  // a uniform suspension, with the mixture's hydrostatic pressure
  tps::scenes::set_sediment<2, double>(
      scene, [](const tps::vec<2, double>&) { return kAlpha0; }, kRhoF, kRhoS);

  sim_t::parameters p;
  p.rho_s = kRhoS;
  p.eos.rho_f0 = kRhoF;
  p.eos.c0 = 15;
  p.viscosity.alpha = 0.05;
  p.held_axes = 1;  // a 1-D column: x held (see two_phase_parameters::held_axes)
  p.drag.omega_s = 0.02;
  p.drag.grain_diameter = 0.2e-3;
  sim_t sim(scene, p);
  sim.run_until(kEndTime);

  const auto h = sim.host_copy();
  double slip = 0, alpha = 0;
  int count = 0;
  for (int i = 0; i < h.size(); ++i) {
    if (h.component<f::kind>()[i] != std::uint8_t(f::particle_kind::fluid)) continue;
    const double z = h.component<f::position>(1)[i];
    if (z < kInteriorLow || z > kInteriorHigh) continue;
    slip += h.component<f::sediment_velocity>(1)[i] - h.component<f::velocity>(1)[i];
    alpha += h.component<f::sediment_fraction>()[i];
    ++count;
  }
  slip /= count, alpha /= count;

  const user::rowe_richardson_zaki_drag<double> drag(p.drag, {{g.dx}, kRhoS, kRhoF, kG});
  const double expected = -drag.terminal_slip(alpha);
  const double rho_m = (1 - alpha) * kRhoF + alpha * kRhoS;
  const double slip_tol = kGradientTol * rho_m / ((1 - alpha) * (kRhoS - kRhoF));
  const double library = -p.drag.omega_s * std::pow(1 - alpha, 2.65 - 1);  // hindered_settling_drag's slip
  const double error = std::abs(slip / expected - 1), gap = std::abs(library / expected - 1);
  std::printf("user closures (%s, %s): n = %.4f, t = %.3f s, %d interior particles, alpha_s %.5f\n",
              decltype(drag)::name, physics::sediment_pressure<double>::name, drag.hindrance_exponent(), sim.time(),
              count, alpha);
  std::printf(
      "  slip u_s - u_f: measured %.6e m/s, user law %.6e m/s (relative error %.2e, tolerance %.2e); "
      "library default law %.6e m/s (gap %.2e)\n",
      slip, expected, error, slip_tol, library, gap);
  if (!(count > 0 && error <= slip_tol && gap > kDiscrimination * slip_tol)) return 1;
  std::printf("consumer: ok\n");
  return 0;
}
