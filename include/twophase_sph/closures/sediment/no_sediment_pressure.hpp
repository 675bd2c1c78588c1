/// \file no_sediment_pressure.hpp
/// \brief The sediment-pressure policy of scenes without grain contact (dilute suspensions):
///        p_s = 0 and ν_s = 0, no stress field, no stress pass.
#pragma once

#include "twophase_sph/closures/sediment/sediment_pressure.hpp"

namespace twophase_sph::closures {

template <class Real>
struct no_sediment_pressure {
  using params = sediment_pressure_params<Real>;
  static constexpr const char* name = "none";
  static constexpr bool enabled = false;
  static constexpr bool needs_strain_rate = false;
  params prm;
  no_sediment_pressure(const params& p, const two_phase_context<Real>&) : prm(p) {}
  TWOPHASE_SPH_FORCEINLINE Real pressure(Real, Real) const { return Real(0); }
  TWOPHASE_SPH_FORCEINLINE Real viscosity(Real, Real) const { return Real(0); }
};

}  // namespace twophase_sph::closures
