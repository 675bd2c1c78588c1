// expect: a density filter must provide `static constexpr bool enabled
#include <twophase_sph/physics/single_phase.hpp>
namespace tps = twophase_sph;
using bad = tps::single_phase<tps::density_filter<int>>;
int main() { return sizeof(bad::density_filter) > 0 ? 0 : 1; }
