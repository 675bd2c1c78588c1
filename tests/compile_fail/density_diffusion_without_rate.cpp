// expect: an enabled density-diffusion closure must provide `Real rate
// A user density diffusion (density_diffusion_closure), enabled, whose rate takes too few arguments.
#include <twophase_sph/physics/single_phase.hpp>
namespace tps = twophase_sph;
template <int Dim, class Real>
struct short_diffusion {
  struct params {
    Real delta = Real(0.1);
  };
  static constexpr const char* name = "short";
  static constexpr bool enabled = true;
  params prm;
  Real rate(const tps::diffusion_pair<Dim, Real>& s) const { return prm.delta * (s.rho_a - s.rho_b); }
};
using bad = tps::single_phase<tps::density_diffusion<short_diffusion>>;
int main() { return sizeof(bad) > 0 ? 0 : 1; }
