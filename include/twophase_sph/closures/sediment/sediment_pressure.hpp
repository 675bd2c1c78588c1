/// \file sediment_pressure.hpp
/// \brief Sediment pressure p_s and the frictional sediment viscosity ν_s of Shi & Yu (2017, SPHERIC talk):
///   p_s = Fr (α_s − α_*)^r / (α^* − α_s)^s              (enduring contact, α_s > α_*)
///       + b² α_s² / (α_s0 − α_s)² · (μ_f + a ρ_s d² |S_s|) |S_s|   (collision/friction)
///   ν_s = η p_s / (ρ_s |S_s|)
///
/// Decisions (docs/model.md, "regularisation"): the denominators are floored, (α^* − α_s) at
/// `contact_floor` = 0.005 and (α_s0 − α_s) at `collision_floor`; (OpenFOAM's alphaDeltaMin
/// 0.05 would equal α^* − α_* = 0.05 of these values and cap p_s at 20 Pa, too little to carry
/// a bed: a 5 cm sand bed needs ≈ 450 Pa, reached at α_s ≈ 0.56 with the floor 0.005);
/// |S_s| is floored at `strain_floor` = 1e-4 1/s and ν_s capped at `nu_max` = 0.1 m²/s
/// (SedFoam's D_small and nuMax, docs/model.md). Parameter sources: Fr, r, s, α_*, α^*
/// from SedFoam's sheet-flow tutorial [verified]; η = sin 30° (GPUSPH's Spinewine case
/// [verified]); a, b, α_s0 are not known from the paper: b = 1, a = 0.1, α_s0 = 0.6 are
/// placeholders to be replaced when the source is available (SedFoam's inactive B_φ = 1,
/// α_max = 0.6).
///
/// A sediment-pressure closure is built as `P(params, two_phase_context)` (the grain density ρ_s
/// comes from the context) and provides `name`, `enabled`, `needs_strain_rate`,
/// `pressure(α_s, |S_s|)` (Pa) and `viscosity(p_s, |S_s|)` (ν_s, m²/s)
/// (core/closure_concepts.hpp, sediment_pressure_closure).
#pragma once

#include "twophase_sph/core/closure_arguments.hpp"
#include "twophase_sph/core/macros.hpp"

#include <cmath>

namespace twophase_sph::closures {

template <class Real>
struct sediment_pressure_params {
  Real fr = Real(0.05);  ///< Pa
  Real r = Real(3);
  Real s = Real(5);
  Real alpha_low = Real(0.53);       ///< α_*: onset of enduring contact
  Real alpha_max = Real(0.58);       ///< α^*: maximum packing
  Real contact_floor = Real(0.005);  ///< floor of α^* − α_s (see the file comment)
  Real b = Real(1);                  ///< placeholder (see file comment)
  Real a = Real(0.1);                ///< placeholder
  Real alpha_s0 = Real(0.6);         ///< placeholder
  Real collision_floor = Real(1e-3);
  Real mu_f = Real(1e-3);  ///< water dynamic viscosity (Pa s)
  Real grain_diameter = Real(2e-4);
  Real eta = Real(0.5);  ///< sin 30°
  Real strain_floor = Real(1e-4);
  Real nu_max = Real(0.1);
};

/// Enduring-contact pressure only.
template <class Real>
struct contact_pressure {
  using params = sediment_pressure_params<Real>;
  static constexpr const char* name = "contact";
  static constexpr bool enabled = true;
  static constexpr bool needs_strain_rate = false;
  params prm;
  Real rho_s;  ///< grain density (kg/m³), from the context
  contact_pressure(const params& p, const two_phase_context<Real>& c) : prm(p), rho_s(c.rho_s) {}
  TWOPHASE_SPH_FORCEINLINE Real contact(Real alpha_s) const {
    if (alpha_s <= prm.alpha_low) return Real(0);
    Real den = prm.alpha_max - alpha_s;
    if (den < prm.contact_floor) den = prm.contact_floor;
    return prm.fr * std::pow(alpha_s - prm.alpha_low, prm.r) / std::pow(den, prm.s);
  }
  TWOPHASE_SPH_FORCEINLINE Real pressure(Real alpha_s, Real /*strain*/) const { return contact(alpha_s); }
  /// ν_s = η p_s / (ρ_s max(|S_s|, floor)), capped at nu_max.
  TWOPHASE_SPH_FORCEINLINE Real viscosity(Real p_s, Real strain) const {
    const Real s = strain > prm.strain_floor ? strain : prm.strain_floor;
    const Real nu = prm.eta * p_s / (rho_s * s);
    return nu < prm.nu_max ? nu : prm.nu_max;
  }
};

/// Enduring contact plus the collisional/frictional term.
template <class Real>
struct contact_and_collision_pressure : contact_pressure<Real> {
  using contact_pressure<Real>::contact_pressure;
  static constexpr const char* name = "contact_and_collision";
  static constexpr bool needs_strain_rate = true;
  TWOPHASE_SPH_FORCEINLINE Real collision(Real alpha_s, Real strain) const {
    const auto& p = this->prm;
    Real den = p.alpha_s0 - alpha_s;
    if (den < p.collision_floor) den = p.collision_floor;
    return p.b * p.b * alpha_s * alpha_s / (den * den) *
           (p.mu_f + p.a * this->rho_s * p.grain_diameter * p.grain_diameter * strain) * strain;
  }
  TWOPHASE_SPH_FORCEINLINE Real pressure(Real alpha_s, Real strain) const {
    return this->contact(alpha_s) + collision(alpha_s, strain);
  }
};

}  // namespace twophase_sph::closures
