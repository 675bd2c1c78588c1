/// \file cell_grid.hpp
/// \brief The uniform grid of cells over a domain: cell sizes ≥ the kernel support radius over
///        `reach` (1 or 2 cells per support), so every neighbour of a particle lies within
///        `reach` cells of its own along each axis.
#pragma once

#include "twophase_sph/core/macros.hpp"
#include "twophase_sph/core/vector.hpp"
#include "twophase_sph/neighbours/domain.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace twophase_sph::neighbours {

/// Cell geometry (trivially copyable). Cells tile the domain exactly: along each axis
/// n = reach · floor(L / (support · (1 + margin))) cells of size L / n ≥ support / reach.
///
/// **Cells per support (`reach`).** With 1 (the default) a particle's neighbours lie in the 3^Dim
/// cells around it; with 2, cells are half as wide and the neighbours lie in the 5^Dim cells
/// around it, a box of 2.5 instead of 3 support radii per axis (1.7× less volume in 3D; with the
/// row trimming of cell_list_view, 1.8× fewer candidates on SPHERIC test 2), for 2^Dim times more cells (two 4-byte ranges each). A reach-2 cell is exactly half of
/// a reach-1 cell in floating point too (the inverse cell size is doubled, which is exact), so
/// the cells of a decomposed run's slab columns (mpi/slab_decomposition.hpp, built with reach 1)
/// never straddle a slab border.
template <int Dim, class Real>
struct cell_grid {
  domain<Dim, Real> box;
  vec<Dim, Real> inv_cell_size;
  vec<Dim, Real> cell_size;
  /// Per axis, a length below which round-off could hide a neighbour: for_each_candidate skips a
  /// cell only when it lies farther than the support plus this slack.
  vec<Dim, Real> slack;
  int n[Dim];
  int reach = 1;  ///< cells per support radius: neighbours lie within `reach` cells along each axis
  Real support_radius;

  /// The cells-per-support values make() accepts: 1 to max_reach.
  static constexpr int max_reach = 2;

  /// Throws std::invalid_argument naming the allowed values unless 1 <= cells_per_support <= max_reach.
  static void check_cells_per_support(int cells_per_support) {
    if (cells_per_support < 1 || cells_per_support > max_reach) {
      std::ostringstream os;
      os << "twophase_sph: cells per support radius is " << cells_per_support << "; allowed: 1 to " << max_reach;
      throw std::invalid_argument(os.str());
    }
  }

  /// Relative margin on the cell size so that round-off in the cell index can never place two
  /// particles closer than the support more than `reach` cells apart.
  static constexpr double size_margin = 1e-5;

  /// Builds the grid; throws std::invalid_argument on a bad domain or support radius, on a
  /// periodic axis shorter than 3 support radii (an image would then interact twice), or on
  /// `cells_per_support` outside [1, max_reach].
  static cell_grid make(const domain<Dim, Real>& box, Real support_radius, int cells_per_support = 1) {
    box.validate();
    check_cells_per_support(cells_per_support);
    if (!(support_radius > Real(0)) || !std::isfinite(double(support_radius))) {
      std::ostringstream os;
      os << "twophase_sph: support radius " << support_radius << " must be positive and finite";
      throw std::invalid_argument(os.str());
    }
    cell_grid g;
    g.box = box;
    g.support_radius = support_radius;
    g.reach = cells_per_support;
    for (int d = 0; d < Dim; ++d) {
      const double L = double(box.length(d));
      const double cells = std::floor(L / (double(support_radius) * (1.0 + size_margin)));
      if (box.periodic[d] && cells < 3) {
        std::ostringstream os;
        os << "twophase_sph: periodic axis " << d << " has length " << L << ", less than 3 support radii ("
           << 3 * double(support_radius) << "); enlarge the domain or reduce h";
        throw std::invalid_argument(os.str());
      }
      if (cells * cells_per_support > 2.0e9) throw std::invalid_argument("twophase_sph: too many cells along one axis");
      g.n[d] = (cells < 1 ? 1 : int(cells)) * cells_per_support;
      g.inv_cell_size[d] = Real(double(g.n[d]) / L);
      g.cell_size[d] = Real(L / double(g.n[d]));
      // a thousandth of a cell, plus the round-off of positions, cell edges and periodic shifts
      const double eps = double(std::numeric_limits<Real>::epsilon());
      g.slack[d] = Real(1e-3 * L / double(g.n[d]) +
                        16 * eps * (std::fabs(double(box.lo[d])) + std::fabs(double(box.hi[d])) + L));
    }
    return g;
  }

  long long cell_count() const {
    long long c = 1;
    for (int d = 0; d < Dim; ++d) c *= n[d];
    return c;
  }

  /// Cell coordinates of a position inside the domain (clamped onto the grid).
  TWOPHASE_SPH_FORCEINLINE ivec<Dim> cell_of(const vec<Dim, Real>& x) const {
    ivec<Dim> c;
    for (int d = 0; d < Dim; ++d) {
      int i = int((x[d] - box.lo[d]) * inv_cell_size[d]);
      c[d] = i < 0 ? 0 : (i >= n[d] ? n[d] - 1 : i);
    }
    return c;
  }

  /// Coordinate of the lower face of cell c along axis d (c may lie outside [0, n): the face of
  /// the periodic image or of a cell beyond the box).
  TWOPHASE_SPH_FORCEINLINE Real lower_face(int d, int c) const { return box.lo[d] + Real(c) * cell_size[d]; }

  /// Row-major index of a cell (used for the cell range arrays whatever the memory order).
  TWOPHASE_SPH_FORCEINLINE unsigned linear_index(const ivec<Dim>& c) const {
    unsigned k = unsigned(c[Dim - 1]);
    for (int d = Dim - 2; d >= 0; --d) k = k * unsigned(n[d]) + unsigned(c[d]);
    return k;
  }
};

}  // namespace twophase_sph::neighbours
