// expect: an integrator must provide `template <class View, class Real> static void correct
// A time integrator (integrator_closure) with a predictor only.
#include <twophase_sph/physics/single_phase.hpp>
namespace tps = twophase_sph;
struct euler {
  static constexpr const char* name = "euler";
  template <class View, class Real>
  static void predict(const View&, int, Real) {}
};
using bad = tps::single_phase<tps::integrator<euler>>;
int main() { return sizeof(bad) > 0 ? 0 : 1; }
