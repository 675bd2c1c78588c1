// expect: a two_phase simulation needs #include <twophase_sph/two_phase_simulation.hpp>
// simulation.hpp alone holds the single-phase model only.
#include <twophase_sph/physics/two_phase.hpp>
#include <twophase_sph/simulation.hpp>

int main() {
  twophase_sph::simulation<2, double, twophase_sph::two_phase<>, twophase_sph::memory::host>* sim = nullptr;
  return sim == nullptr ? int(sizeof(*sim)) : 0;
}
