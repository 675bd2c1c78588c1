/// \file mixture_hydrostatic.hpp
/// \brief The hydrostatic pressure of a sediment–water mixture at rest,
///        p(z) = |g| ∫_z^{surface} ρ_m(z') dz',  ρ_m = (1 − α_s) ρ_f0 + α_s ρ_s,
///        by Simpson's rule on 64 intervals of each particle's column: one function behind
///        scenes::set_sediment (α_s given as a function of position) and the two-phase initial
///        state of a scene that gives α_s per particle and no pressure.
#pragma once

#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/scenes/scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <utility>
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
/// the scene's own α_s: at a height of a particle's column (the lattice cells of its horizontal
/// position), the α_s of the fluid particle of that column nearest in height; a column without
/// fluid (a side wall) takes the nearest column with fluid. A scene whose α_s is uniform gets the
/// pressure set_sediment gives it.
template <int Dim, class Real>
std::vector<Real> mixture_hydrostatic_pressure(const scene<Dim, Real>& s, double rho_f0, double rho_s) {
  using column_index = std::array<long, Dim - 1>;
  using sample = std::pair<Real, Real>;  // (height, α_s) of a fluid particle
  const double g = std::sqrt(double(norm2<Dim, Real>(s.gravity)));
  const double dx = double(s.dx);
  auto column_of = [dx](const vec<Dim, Real>& x) {
    column_index c{};
    for (int d = 0; d < Dim - 1; ++d) c[std::size_t(d)] = long(std::floor(double(x[d]) / dx));
    return c;
  };
  std::map<column_index, std::vector<sample>> columns;
  const std::size_t n = s.position.size();
  for (std::size_t i = 0; i < n; ++i)
    if (s.kind[i] == std::uint8_t(fields::particle_kind::fluid))
      columns[column_of(s.position[i])].emplace_back(s.position[i][Dim - 1],
                                                     s.sediment_fraction.empty() ? Real(0) : s.sediment_fraction[i]);
  for (auto& c : columns) std::sort(c.second.begin(), c.second.end());
  std::map<column_index, typename std::map<column_index, std::vector<sample>>::const_iterator> nearest_of;
  auto nearest_column = [&columns, &nearest_of](const column_index& c) {
    const auto known = nearest_of.find(c);
    if (known != nearest_of.end()) return known->second;
    auto best = columns.cbegin();
    long best_distance = -1;
    for (auto it = columns.cbegin(); it != columns.cend(); ++it) {
      long distance = 0;
      for (std::size_t d = 0; d < c.size(); ++d) distance = std::max(distance, std::abs(it->first[d] - c[d]));
      if (best_distance < 0 || distance < best_distance) best = it, best_distance = distance;
    }
    nearest_of.emplace(c, best);
    return best;
  };
  std::vector<Real> p(n, Real(0));
  for (std::size_t i = 0; i < n && !columns.empty(); ++i) {
    auto it = std::as_const(columns).find(column_of(s.position[i]));
    if (it == columns.cend()) it = nearest_column(column_of(s.position[i]));  // a side wall
    const std::vector<sample>& column = it->second;
    p[i] = Real(mixture_column_pressure<Real>(
        double(s.position[i][Dim - 1]), double(s.surface_level), g, rho_f0, rho_s, [&column](Real z) {
          auto above = std::lower_bound(column.begin(), column.end(), sample(z, Real(-1)));
          if (above == column.end()) return column.back().second;
          if (above == column.begin()) return above->second;
          const auto below = above - 1;
          return z - below->first < above->first - z ? below->second : above->second;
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
