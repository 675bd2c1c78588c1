// expect: a single-phase turbulence closure must provide `void stress
// The two-phase turbulence closure given to the single-phase model (sps_turbulence_closure needs stress()).
#include <twophase_sph/closures/sediment/damped_smagorinsky.hpp>
#include <twophase_sph/physics/single_phase.hpp>
namespace tps = twophase_sph;
using bad = tps::single_phase<tps::turbulence<tps::closures::damped_smagorinsky>>;
int main() { return sizeof(bad) > 0 ? 0 : 1; }
