/// \file slab_decomposition.hpp
/// \brief Splitting the domain into slabs of whole cells along one axis, balanced by particle
///        count; which rank owns a position and which ranks need it as a ghost. No MPI here:
///        every rank computes the same split from the same counts.
#pragma once

#include "twophase_sph/core/macros.hpp"
#include "twophase_sph/neighbours/cell_grid.hpp"
#include "twophase_sph/neighbours/domain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace twophase_sph::mpi {

/// The device-copyable part of a slab split: enough to find a particle's owner and to tell
/// whether it lies within the halo of another slab.
template <int Dim, class Real>
struct slab_view {
  const int* first_column = nullptr;  ///< ranks + 1 entries: slab q holds columns [first_column[q], first_column[q+1])
  int ranks = 1;
  int axis = 0;
  int columns = 1;           ///< cells along the axis
  Real lo = Real(0);         ///< domain bounds along the axis
  Real inv_width = Real(1);  ///< columns per metre (as cell_grid computes it)
  double width = 1;          ///< column width (m)
  double length = 1;         ///< domain length along the axis (m)
  bool periodic = false;

  /// The column of coordinate x (already wrapped on a periodic axis), clamped like cell_grid.
  TWOPHASE_SPH_HOST_DEVICE int column_of(Real x) const {
    int c = int((x - lo) * inv_width);
    return c < 0 ? 0 : (c >= columns ? columns - 1 : c);
  }
  /// The rank owning column c (binary search over the slab starts).
  TWOPHASE_SPH_HOST_DEVICE int owner_of_column(int c) const {
    int a = 0, b = ranks - 1;
    while (a < b) {
      const int m = (a + b + 1) / 2;
      if (first_column[m] <= c) a = m;
      else b = m - 1;
    }
    return a;
  }
  /// Distance along the axis from x to slab q (0 inside; the nearer image on a periodic axis).
  TWOPHASE_SPH_HOST_DEVICE double distance_to_slab(double x, int q) const {
    const double a = double(lo) + first_column[q] * width, b = double(lo) + first_column[q + 1] * width;
    auto gap = [&](double y) { return y < a ? a - y : (y > b ? y - b : 0.0); };
    double d = gap(x);
    if (periodic) {
      const double d1 = gap(x - length), d2 = gap(x + length);
      d = d1 < d ? d1 : d;
      d = d2 < d ? d2 : d;
    }
    return d;
  }
};

/// A split of the domain along `axis` into `ranks` slabs of whole cell columns.
/// \tparam Dim 2 or 3. \tparam Real float or double (of the positions).
template <int Dim, class Real>
class slab_decomposition {
 public:
  slab_decomposition() = default;

  /// The split whose slabs hold as equal particle counts as whole columns allow.
  /// \param box      the simulation domain
  /// \param support  the kernel support radius (the cell list's cells are at least this wide)
  /// \param axis     0 … Dim-1, or -1 for the longest axis of the box
  /// \param ranks    number of slabs (≥ 1)
  /// \param column_counts particles per cell column along the axis (see columns_of)
  /// Throws std::invalid_argument when there are fewer columns than ranks.
  static slab_decomposition balanced(const neighbours::domain<Dim, Real>& box, Real support, int axis, int ranks,
                                     const std::vector<long>& column_counts) {
    slab_decomposition s = empty(box, support, axis, ranks);
    if (int(column_counts.size()) != s.columns_)
      throw std::invalid_argument("twophase_sph::mpi: column_counts has " + std::to_string(column_counts.size()) +
                                  " entries for " + std::to_string(s.columns_) + " columns");
    long total = 0;
    for (long c : column_counts) total += c;
    // border q goes at the column boundary whose running count is nearest to q N / P ...
    long running = 0;
    int q = 1;
    for (int c = 0; c < s.columns_ && q < ranks; ++c) {
      const long before = running;
      running += column_counts[std::size_t(c)];
      while (q < ranks && double(running) * ranks >= double(total) * q) {
        const double target = double(total) * q / ranks;
        s.first_[std::size_t(q)] = (target - double(before) < double(running) - target) ? c : c + 1;
        ++q;
      }
    }
    for (; q < ranks; ++q) s.first_[std::size_t(q)] = s.columns_;
    // ... then every slab gets at least one column
    for (q = 1; q < ranks; ++q)
      s.first_[std::size_t(q)] = std::max(s.first_[std::size_t(q)], s.first_[std::size_t(q - 1)] + 1);
    for (q = ranks - 1; q >= 1; --q)
      s.first_[std::size_t(q)] = std::min(s.first_[std::size_t(q)], s.first_[std::size_t(q + 1)] - 1);
    return s;
  }

  /// Columns of equal count (no particle counts needed): for tests and for a first guess.
  static slab_decomposition uniform(const neighbours::domain<Dim, Real>& box, Real support, int axis, int ranks) {
    slab_decomposition s = empty(box, support, axis, ranks);
    for (int q = 0; q <= ranks; ++q) s.first_[std::size_t(q)] = int((long(s.columns_) * q) / ranks);
    return s;
  }

  /// Particles per column of the positions x[i][axis] (host), for balanced().
  template <class Positions>
  static std::vector<long> columns_of(const neighbours::domain<Dim, Real>& box, Real support, int axis,
                                      const Positions& x) {
    const slab_decomposition s = empty(box, support, axis, 1);
    const slab_view<Dim, Real> v = s.view();
    std::vector<long> counts(std::size_t(s.columns_), 0);
    for (const auto& p : x) counts[std::size_t(v.column_of(box.wrap(p)[s.axis_]))] += 1;
    return counts;
  }

  int ranks() const { return ranks_; }
  int axis() const { return axis_; }
  int columns() const { return columns_; }
  /// Slab q holds columns [first_column(q), first_column(q + 1)).
  int first_column(int q) const { return first_[std::size_t(q)]; }
  const std::vector<int>& first_columns() const { return first_; }
  /// Coordinate bounds of slab q along the axis.
  double slab_lo(int q) const { return double(box_.lo[axis_]) + first_[std::size_t(q)] * width_; }
  double slab_hi(int q) const { return double(box_.lo[axis_]) + first_[std::size_t(q + 1)] * width_; }
  double column_width() const { return width_; }

  /// A view whose first_column points at `first_columns` (a copy of first_columns() in the
  /// memory space where the view is used); host by default.
  slab_view<Dim, Real> view(const int* first_columns_data = nullptr) const {
    slab_view<Dim, Real> v;
    v.first_column = first_columns_data ? first_columns_data : first_.data();
    v.ranks = ranks_;
    v.axis = axis_;
    v.columns = columns_;
    v.lo = box_.lo[axis_];
    v.inv_width = inv_width_;
    v.width = width_;
    v.length = double(box_.length(axis_));
    v.periodic = box_.periodic[axis_];
    return v;
  }

  /// The ranks other than `rank` whose slab comes within `halo` of slab `rank` (candidates
  /// for its ghosts), in increasing order.
  std::vector<int> neighbours_of(int rank, double halo) const {
    std::vector<int> out;
    const slab_view<Dim, Real> v = view();
    for (int q = 0; q < ranks_; ++q) {
      if (q == rank) continue;
      const double a = slab_lo(rank), b = slab_hi(rank);
      // nearest approach of the two intervals: distance from slab q to either end or inside
      const double d = std::min(v.distance_to_slab(a, q), v.distance_to_slab(b, q));
      const bool overlap = slab_lo(q) < b && slab_hi(q) > a;
      if (overlap || d <= halo) out.push_back(q);
    }
    return out;
  }

 private:
  static slab_decomposition empty(const neighbours::domain<Dim, Real>& box, Real support, int axis, int ranks) {
    if (ranks < 1) throw std::invalid_argument("twophase_sph::mpi: the number of ranks must be at least 1");
    if (axis < -1 || axis >= Dim)
      throw std::invalid_argument("twophase_sph::mpi: decomposition axis " + std::to_string(axis) +
                                  " is not -1 (longest) or 0 … " + std::to_string(Dim - 1));
    slab_decomposition s;
    s.box_ = box;
    if (axis < 0) {
      axis = 0;
      for (int d = 1; d < Dim; ++d)
        if (box.length(d) > box.length(axis)) axis = d;
    }
    const auto grid = neighbours::cell_grid<Dim, Real>::make(box, support);
    s.axis_ = axis;
    s.ranks_ = ranks;
    s.columns_ = grid.n[axis];
    s.inv_width_ = grid.inv_cell_size[axis];
    s.width_ = double(box.length(axis)) / s.columns_;
    if (s.columns_ < ranks) {
      std::ostringstream os;
      os << "twophase_sph::mpi: " << ranks << " ranks cannot split axis " << axis << " of " << s.columns_
         << " cell columns (at least one column per rank): use fewer ranks, a longer axis or a finer dx";
      throw std::invalid_argument(os.str());
    }
    s.first_.assign(std::size_t(ranks + 1), 0);
    s.first_.back() = s.columns_;
    return s;
  }

  neighbours::domain<Dim, Real> box_{};
  int ranks_ = 1, axis_ = 0, columns_ = 1;
  Real inv_width_ = Real(1);
  double width_ = 1;
  std::vector<int> first_;
};

}  // namespace twophase_sph::mpi
