/// \file poiseuille_series.hpp
/// \brief Exact velocity of plane Poiseuille flow started from rest (Morris, Fox & Zhu 1997): the
///        reference of the Poiseuille validations, the decomposed-run test and the accuracy benchmark.
///
/// Fluid between no-slip plates at z = 0 and z = L, at rest at t = 0, driven by the body force
/// (acceleration) F along the plates, kinematic viscosity ν. The velocity along the plates is
///   u(z, t) = F/(2ν) z (L − z)
///             − Σ_{n ≥ 0} 4 F L² / (ν π³ (2n+1)³) sin((2n+1) π z / L) exp(−(2n+1)² π² ν t / L²),
/// the steady parabola minus its decaying Fourier sine series (sign as in tests/data/README.md).
/// The series is summed to 200 terms: the last term is below 10^-7 of the first at t = 0, and
/// far less for t > 0, where every term is damped by its exponential.
#pragma once

#include <cmath>

namespace twophase_sph::reference {

/// u(z, t) of plane Poiseuille flow from rest between walls z = 0 and z = L (see the file comment).
inline double poiseuille_velocity(double z, double t, double L, double nu, double F) {
  const double pi = 3.14159265358979323846;
  double u = F / (2 * nu) * z * (L - z);
  for (int n = 0; n < 200; ++n) {
    const double k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * pi * pi * pi * k * k * k) * std::sin(k * pi * z / L) *
         std::exp(-k * k * pi * pi * nu * t / (L * L));
  }
  return u;
}

}  // namespace twophase_sph::reference
