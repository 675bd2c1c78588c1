// expect: a viscosity closure must provide `vec<Dim, Real> acceleration
// A user viscosity (viscosity_closure) whose pair term returns a scalar.
#include <twophase_sph/physics/single_phase.hpp>
namespace tps = twophase_sph;
template <int Dim, class Real>
struct scalar_viscosity {
  struct params {
    Real alpha = Real(0.01);
  };
  static constexpr const char* name = "scalar";
  static constexpr bool is_laminar = false;
  static constexpr bool no_slip_walls = false;
  using extra_fields = tps::field_list<>;
  params prm;
  Real acceleration(const tps::pair_state<Dim, Real>& s) const { return prm.alpha * s.r2; }
};
using bad = tps::single_phase<tps::viscosity<scalar_viscosity>>;
int main() { return sizeof(bad) > 0 ? 0 : 1; }
