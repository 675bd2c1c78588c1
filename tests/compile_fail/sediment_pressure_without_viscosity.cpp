// expect: a sediment-pressure closure must provide `Real viscosity
// A user sediment pressure (sediment_pressure_closure) without the frictional viscosity nu_s(p_s, |S_s|).
#include <twophase_sph/physics/two_phase.hpp>
namespace tps = twophase_sph;
template <class Real>
struct linear_pressure {
  struct params {
    Real k = Real(100);
  };
  static constexpr const char* name = "linear";
  static constexpr bool enabled = true;
  static constexpr bool needs_strain_rate = false;
  params prm;
  linear_pressure(const params& p, const tps::two_phase_context<Real>&) : prm(p) {}
  Real pressure(Real alpha_s, Real) const { return prm.k * alpha_s; }
};
using bad = tps::two_phase<tps::sediment_pressure<linear_pressure>>;
int main() { return sizeof(bad) > 0 ? 0 : 1; }
