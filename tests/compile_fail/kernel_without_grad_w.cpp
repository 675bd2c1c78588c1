// expect: a kernel must provide `vec<Dim, Real> grad_w
// A kernel (smoothing_kernel) with everything but the gradient vector.
#include <twophase_sph/kernels/kernel_option.hpp>
#include <twophase_sph/physics/single_phase.hpp>
namespace tps = twophase_sph;
template <int Dim, class Real>
struct hat_kernel {
  static constexpr int dim = Dim;
  using real_type = Real;
  static constexpr Real support_factor = Real(1);
  static constexpr const char* name = "hat";
  Real h_;
  explicit hat_kernel(Real h) : h_(h) {}
  Real h() const { return h_; }
  Real support_radius() const { return h_; }
  Real w(Real r) const { return r < h_ ? h_ - r : Real(0); }
  Real dw_dr(Real r) const { return r < h_ ? Real(-1) : Real(0); }
  Real grad_factor(Real r) const { return r > Real(0) ? dw_dr(r) / r : Real(0); }
};
using bad = tps::single_phase<tps::kernel<hat_kernel>>;
int main() { return sizeof(bad) > 0 ? 0 : 1; }
