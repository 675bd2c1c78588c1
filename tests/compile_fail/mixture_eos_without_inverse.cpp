// expect: a mixture equation of state must provide `double water_partial_density
// A mixture equation of state (mixture_equation_of_state) without the inverse the initial state needs.
#include <twophase_sph/core/closure_concepts.hpp>
namespace tps = twophase_sph;
struct linear_mixture_eos {
  struct params {
    double rho_f0 = 1000, c0 = 20;
  };
  static constexpr const char* name = "linear_mixture";
  params prm;
  explicit linear_mixture_eos(const params& p) : prm(p) {}
  double pressure(double q, double alpha_s) const { return prm.c0 * prm.c0 * (q + alpha_s * prm.rho_f0 - prm.rho_f0); }
  double sound_speed(double, double) const { return prm.c0; }
};
static_assert(tps::check_mixture_equation_of_state<linear_mixture_eos, double>());
int main() { return 0; }
