/// \file sedimentation_column.hpp
/// \brief The dense sedimentation case of Pham Van Bang et al. (2008) (docs/validation.md):
///        its physics, parameters, accelerated clock and interface heights, shared by
///        examples/06_sedimentation_column and tests/validation/test_sedimentation_column.cpp.
///
/// Material (SedFoam's 1DSedim): d = 290 µm, ρ_s = 1050 kg/m³ in a fluid of ρ_f = 950 kg/m³,
/// ν_f = 2.105e-5 m²/s. Closures: Stokes drag γ0 = 18 μ/d² (Re_p ~ 1e-3), hindrance so that the
/// drag per unit mixture volume goes as (1 − α_s)^-3.15 like SedFoam's hExp = 3.15, i.e.
/// n = 5.15 in γ = γ0 (1 − α_s)^(2−n); with it the suspension top falls at 6.4e-6 m/s (α_s 0.5),
/// the measured rate being 6.9e-6 m/s. Contact pressure Fr = 0.05 Pa, r = 3, s = 5 (SedFoam),
/// α_* = 0.57 and α^* = 0.62: calibrated (not from the paper) so that the deposit sits at the
/// measured concentration 0.58–0.60; with SedFoam's maximum packing 0.6 and α_* = 0.55 it
/// sat at 0.57 and grew 1.3 times too fast (the bed front rises at F(α0)/(α_bed − α0)). Sediment friction viscosity capped at
/// 1e-4 m²/s: the compaction is one-dimensional and shear-free, so ν_s plays no part, and an
/// uncapped ν_s would limit Δt to 0.125 h²/ν_s.
///
/// Accelerated clock: the experiment lasts ~1200 s, 10⁸ acoustic steps of a weakly compressible
/// model. The flow is drag-dominated and quasi-static (relaxation time ρ_s/γ ≈ 3e-5 s against a
/// process time of 1e3 s), so dividing γ0 and ν_f by a factor F leaves every force balance
/// unchanged and runs the same process F times faster: model time t_m = t / F. With F = 1000 the
/// relaxation time becomes 0.03 s against 1.2 s (still 1/40), the viscous-to-drag ratio keeps its
/// physical value, and speeds stay below 1 % of the sound speed. Heights are compared at
/// t = F t_m − t_adj, t_adj = 172 s (the clock shift between experiment and the SedFoam initial
/// profile).
#pragma once

#include "twophase_sph/closures/sediment/hindered_settling.hpp"
#include "twophase_sph/closures/sediment/sediment_pressure.hpp"
#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/physics/two_phase.hpp"
#include "twophase_sph/scenes/sediment_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace twophase_sph::cases {

/// The case's physics: contact pressure, the default hindered drag and mixture Shepard filter.
using sedimentation_physics = two_phase<sediment_pressure<closures::contact_pressure>>;

/// Measured heights (m above the bottom) at experimental time t (s), as packaged in SedFoam.
struct sedimentation_observation {
  double t, top_of_suspension, top_of_deposit;
};
inline const std::vector<sedimentation_observation>& pham_van_bang_2008() {
  static const std::vector<sedimentation_observation> data = {
      {0, 0.0523, 0.0055},   {120, 0.0516, 0.0102},  {240, 0.0508, 0.0141},  {360, 0.0500, 0.0180},
      {480, 0.0492, 0.0219}, {600, 0.0484, 0.0258},  {720, 0.0477, 0.0297},  {840, 0.0469, 0.0344},
      {960, 0.0461, 0.0383}, {1080, 0.0453, 0.0422}, {1140, 0.0445, 0.0438}, {1200, 0.0445, 0.0438}};
  return data;
}
inline constexpr double pham_van_bang_clock_shift = 172;  ///< experimental t = 0 is model t = 172 s

/// Sets the case's closure parameters on p (a two_phase_parameters of sedimentation_physics)
/// for the speed-up factor F (see the file comment).
template <class Params>
void set_sedimentation_parameters(Params& p, double speedup) {
  using Real = decltype(p.rho_s);
  const double rho_f = 950, rho_s = 1050, nu_f = 2.105e-5, d = 290e-6, g = 9.81, H = 0.06;
  p.eos.rho_f0 = Real(rho_f);
  p.eos.c0 = Real(10 * std::sqrt(g * H));
  p.rho_s = Real(rho_s);
  p.drag.gamma0 = Real(closures::stokes_drag_coefficient(d, rho_f * nu_f) / speedup);
  p.drag.n = Real(5.15);
  p.drag.alpha_cap = Real(0.62);
  p.sediment_pressure.alpha_low = Real(0.57);
  p.sediment_pressure.alpha_max = Real(0.62);
  p.sediment_pressure.nu_max = Real(1e-4);
  if constexpr (requires { p.viscosity.nu; }) p.viscosity.nu = Real(nu_f / speedup);
  if constexpr (requires { p.viscosity.alpha; }) p.viscosity.alpha = Real(0.02);
}

/// Heights of the top of the suspension (highest level with α_s ≥ 0.25) and of the deposit
/// (top of the layer with α_s ≥ 0.55 that rests on the bottom) from the particles of a column:
/// α_s averaged over horizontal bins of one spacing, the level interpolated linearly between the
/// last bin at or above the threshold and the bin above it.
struct interface_heights {
  double top_of_suspension = 0, top_of_deposit = 0;
};
template <class Host>
interface_heights measure_interfaces(const Host& h, double dx, double height) {
  const int bins = int(std::ceil(height * 1.2 / dx));
  std::vector<double> sum(bins, 0), z(bins, 0);
  std::vector<int> count(bins, 0);
  for (int i = 0; i < h.size(); ++i) {
    if (h.template component<fields::kind>()[i] != std::uint8_t(fields::particle_kind::fluid)) continue;
    const double zi = h.template component<fields::position>(1)[i];
    const int b = std::clamp(int(zi / dx), 0, bins - 1);
    sum[b] += h.template component<fields::sediment_fraction>()[i], z[b] += zi, ++count[b];
  }
  auto level = [&](double threshold, bool from_bottom) {
    int top = -1;
    for (int b = 0; b < bins; ++b) {
      if (count[b] == 0) continue;
      if (sum[b] / count[b] >= threshold) top = b;
      else if (from_bottom) break;
    }
    if (top < 0) return 0.0;
    const double a0 = sum[top] / count[top], z0 = z[top] / count[top];
    if (top + 1 >= bins || count[top + 1] == 0) return z0;
    const double a1 = sum[top + 1] / count[top + 1], z1 = z[top + 1] / count[top + 1];
    return z0 + (a0 - threshold) / (a0 - a1) * (z1 - z0);
  };
  return {level(0.25, false), level(0.55, true)};
}

}  // namespace twophase_sph::cases
