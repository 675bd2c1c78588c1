// expect: a drag closure must provide `Real hindrance_exponent
// A user drag law (drag_closure, core/closure_concepts.hpp) that forgets the exponent the sediment flux reads.
#include <twophase_sph/physics/two_phase.hpp>
namespace tps = twophase_sph;
template <class Real>
struct constant_drag {
  struct params {
    Real gamma = Real(1e5);
  };
  static constexpr const char* name = "constant";
  params prm;
  constant_drag(const params& p, const tps::two_phase_context<Real>&) : prm(p) {}
  Real gamma(Real) const { return prm.gamma; }
};
using bad = tps::two_phase<tps::drag<constant_drag>>;
int main() { return sizeof(bad) > 0 ? 0 : 1; }
