// expect: an equation of state must provide `Real sound_speed
// A water equation of state (equation_of_state) without the sound speed the time step needs.
#include <twophase_sph/core/closure_concepts.hpp>
namespace tps = twophase_sph;
struct linear_eos {
  struct params {
    double rho0 = 1000, c0 = 20;
  };
  static constexpr const char* name = "linear";
  params prm;
  explicit linear_eos(const params& p) : prm(p) {}
  double pressure(double rho) const { return prm.c0 * prm.c0 * (rho - prm.rho0); }
  double density(double p) const { return prm.rho0 + p / (prm.c0 * prm.c0); }
};
static_assert(tps::check_equation_of_state<linear_eos, double>());
int main() { return 0; }
