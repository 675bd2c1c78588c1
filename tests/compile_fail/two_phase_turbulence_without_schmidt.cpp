// expect: a two-phase turbulence closure must provide `Real schmidt
// A user two-phase turbulence model (two_phase_turbulence_closure) without the turbulent Schmidt number.
#include <twophase_sph/physics/two_phase.hpp>
namespace tps = twophase_sph;
template <int Dim, class Real>
struct mixing_length {
  struct params {
    Real length = Real(0.01);
  };
  static constexpr const char* name = "mixing_length";
  static constexpr bool enabled = true;
  using extra_fields = tps::field_list<tps::fields::water_stress, tps::fields::turbulent_viscosity>;
  params prm;
  mixing_length(const params& p, const tps::closure_context<Real>&) : prm(p) {}
  Real eddy_viscosity(Real strain_rate, Real) const { return prm.length * prm.length * strain_rate; }
};
using bad = tps::two_phase<tps::turbulence<mixing_length>>;
int main() { return sizeof(bad) > 0 ? 0 : 1; }
