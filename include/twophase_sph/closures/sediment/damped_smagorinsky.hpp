/// \file damped_smagorinsky.hpp
/// \brief Shi & Yu's turbulence closure for both phases: Smagorinsky eddy viscosity damped by
///        the sediment,  ν_t,k = (C_s Δ)² |S_k| (1 − α_s/α_sm)^n,  |S| = √(2 S_ij S_ij),
///        τ_k^SPS = ν_t,k (∂_j u_k,i + ∂_i u_k,j),  k = f (water), s (sediment),
///        and the Schmidt number Sc of the turbulent-suspension terms.
///
/// Parameter sources (docs/model.md; the paper's own values are unknown):
/// C_s = 0.12 (Dalrymple & Rogers 2006); α_sm = 0.58, the maximum packing of the contact
/// pressure, so that ν_t vanishes in a packed bed; n = 1 (SedFoam's analogous expoLM = 1);
/// Sc = 1 (common range 0.5–1); Δ = dx (the context's).
///
/// A two-phase turbulence closure is built as `T(params, closure_context)` and provides `name`,
/// `enabled`, `extra_fields`, and (enabled) `eddy_viscosity(|S|, α_s)` and `schmidt()`
/// (core/closure_concepts.hpp). `closures::no_turbulence` is the "none" choice.
#pragma once

#include "twophase_sph/core/closure_arguments.hpp"
#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/core/macros.hpp"

#include <cmath>

namespace twophase_sph::closures {

template <int Dim, class Real>
struct damped_smagorinsky {
  struct params {
    Real c_s = Real(0.12);       ///< Smagorinsky constant
    Real alpha_sm = Real(0.58);  ///< concentration at which the eddy viscosity vanishes
    Real exponent = Real(1);     ///< damping exponent n
    Real schmidt = Real(1);      ///< turbulent Schmidt number Sc
  };
  static constexpr const char* name = "damped_smagorinsky";
  static constexpr bool enabled = true;
  using extra_fields = field_list<fields::water_stress, fields::turbulent_viscosity>;
  params prm;
  Real delta;  ///< filter width Δ (m): the particle spacing dx of the context
  damped_smagorinsky(const params& p, const closure_context<Real>& c) : prm(p), delta(c.dx) {}
  TWOPHASE_SPH_FORCEINLINE Real eddy_viscosity(Real abs_s, Real alpha_s) const {
    Real d = Real(1) - alpha_s / prm.alpha_sm;
    d = d < Real(0) ? Real(0) : d;
    const Real damp = prm.exponent == Real(1) ? d : std::pow(d, prm.exponent);
    const Real l = prm.c_s * delta;
    return l * l * abs_s * damp;
  }
  TWOPHASE_SPH_FORCEINLINE Real schmidt() const { return prm.schmidt; }
};

}  // namespace twophase_sph::closures
