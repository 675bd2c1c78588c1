// expect: a sediment-flux closure must provide `Real pair
// A user sediment flux (sediment_flux_closure) that names its pair flux otherwise.
#include <twophase_sph/physics/two_phase.hpp>
namespace tps = twophase_sph;
template <int Dim, class Real>
struct centred_flux {
  struct params {};
  static constexpr const char* name = "centred";
  params prm;
  template <class Drag>
  centred_flux(const params& p, const tps::two_phase_context<Real>&, const Drag&) : prm(p) {}
  Real flux(const tps::sediment_flux_pair<Real>& s) const { return s.alpha_a * s.wa_g + s.alpha_b * s.wb_g; }
};
using bad = tps::two_phase<tps::sediment_flux<centred_flux>>;
int main() { return sizeof(bad) > 0 ? 0 : 1; }
