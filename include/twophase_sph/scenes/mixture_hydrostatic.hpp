/// \file mixture_hydrostatic.hpp
/// \brief The hydrostatic pressure of a sediment–water mixture at rest,
///        p(z) = |g| ∫_z^{surface} ρ_m(z') dz',  ρ_m = (1 − α_s) ρ_f0 + α_s ρ_s,
///        by Simpson's rule on 64 intervals of each particle's column: one function behind
///        scenes::set_sediment (α_s given as a function of position) and the two-phase initial
///        state of a scene that gives α_s per particle and no pressure.
#pragma once

#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/scenes/scene.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace twophase_sph::scenes {

/// |g| ∫_{z0}^{z1} ρ_m dz (0 when z1 ≤ z0); alpha_at(z) is α_s at height z (Real), taken as 0
/// below z = 0 (walls).
template <class Real, class AlphaAt>
double mixture_column_pressure(double z0, double z1, double g, double rho_f0, double rho_s, AlphaAt&& alpha_at) {
  if (z1 <= z0) return 0.0;
  const int m = 64;
  const double dz = (z1 - z0) / m;
  double sum = 0;
  for (int k = 0; k <= m; ++k) {
    const Real z = Real(z0 + k * dz);
    const double a = z >= Real(0) ? double(alpha_at(z)) : 0.0;
    const double rho_m = (1 - a) * rho_f0 + a * rho_s;
    sum += rho_m * (k == 0 || k == m ? 1 : (k % 2 ? 4 : 2));
  }
  return g * sum * dz / 3;
}

/// The hydrostatic mixture pressure of every particle of `s` (surface at s.surface_level) from
/// the scene's own α_s: at a point of a column, the α_s of the fluid particle whose lattice cell
/// holds it (0 where there is none).
template <int Dim, class Real>
std::vector<Real> mixture_hydrostatic_pressure(const scene<Dim, Real>& s, double rho_f0, double rho_s) {
  const double g = std::sqrt(double(norm2<Dim, Real>(s.gravity)));
  const double dx = double(s.dx);
  auto cell = [dx](double x) { return long(std::floor(x / dx)); };
  auto key = [](const long (&c)[3]) {
    const long o = 1L << 20;
    return (std::uint64_t(c[0] + o) << 42) | (std::uint64_t(c[1] + o) << 21) | std::uint64_t(c[2] + o);
  };
  std::unordered_map<std::uint64_t, Real> alpha_of_cell;
  const std::size_t n = s.position.size();
  for (std::size_t i = 0; i < n && !s.sediment_fraction.empty(); ++i) {
    if (s.kind[i] != std::uint8_t(fields::particle_kind::fluid)) continue;
    long c[3] = {0, 0, 0};
    for (int d = 0; d < Dim; ++d) c[d] = cell(double(s.position[i][d]));
    alpha_of_cell[key(c)] = s.sediment_fraction[i];
  }
  std::vector<Real> p(n, Real(0));
  for (std::size_t i = 0; i < n; ++i) {
    long c[3] = {0, 0, 0};
    for (int d = 0; d < Dim - 1; ++d) c[d] = cell(double(s.position[i][d]));
    p[i] = Real(mixture_column_pressure<Real>(double(s.position[i][Dim - 1]), double(s.surface_level), g, rho_f0,
                                              rho_s, [&](Real z) {
                                                long at[3] = {c[0], c[1], c[2]};
                                                at[Dim - 1] = cell(double(z));
                                                const auto it = alpha_of_cell.find(key(at));
                                                return it == alpha_of_cell.end() ? Real(0) : it->second;
                                              }));
  }
  return p;
}

/// Sets s.pressure to the hydrostatic mixture pressure of the scene's α_s (see above) and
/// records the densities it used (scene::pressure_rho_f0, pressure_rho_s).
template <int Dim, class Real>
void set_mixture_pressure(scene<Dim, Real>& s, double rho_f0, double rho_s) {
  s.pressure = mixture_hydrostatic_pressure(s, rho_f0, rho_s);
  s.pressure_rho_f0 = rho_f0;
  s.pressure_rho_s = rho_s;
}

}  // namespace twophase_sph::scenes
