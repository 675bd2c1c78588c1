/// \file cell_list_view.hpp
/// \brief The neighbour-iteration interface that pair functors use (trivially copyable).
///
/// \code
///   // inside a functor's operator()(int a), with `cells` a cell_list_view captured by value:
///   cells.for_each_neighbour(x_a, [&](int b, const vec<Dim, Real>& r_ab, Real r2) { ... });
/// \endcode
/// `r_ab` is x_a − x_b, taken across periodic faces by minimum image; the particle a itself is
/// visited too (r2 = 0). Neighbours are all b with |r_ab|² < support².
///
/// **Batched visits.** Only about one candidate in 3 (2D) to 6 (3D) of the 3^Dim cells is a
/// neighbour. On a GPU the 32 threads of a warp test their candidates in lock step, so if the pair
/// work ran at each hit, nearly every step would have some thread with a hit and the warp would
/// pay the pair work once per *candidate*, not per neighbour. With a batch B > 0 (visit_tuning),
/// for_each_neighbour first collects up to B hits per thread (index, r_ab and r²), and runs the
/// pair work on the collected hits when any thread of the warp has a full batch (a warp vote),
/// and at the end. The hits are visited in candidate order either way, so sums are bit-identical
/// to the unbatched loop (B = 0: the plain loop).
///
/// The tuning is a template parameter of the view (and of cell_list), chosen per physics with the
/// option tps::neighbour_visits<B, MergedRows>; two translation units with different choices
/// instantiate different types, so they may live in one program.
#pragma once

#include "twophase_sph/core/macros.hpp"
#include "twophase_sph/core/options.hpp"
#include "twophase_sph/core/vector.hpp"
#include "twophase_sph/neighbours/cell_grid.hpp"

#include <cmath>
#include <cstdint>

namespace twophase_sph::neighbours {

/// How the neighbour loop visits candidates (see the file comment).
/// 	param Batch neighbours collected per thread before the pair work runs (0: no batching).
///         Default 0 until the batched loop has been measured and validated on a GPU
///         (benchmarks/NOTES.md); the benchmark target dam_break_3d_benchmark_batched uses 8.
///         On CPUs, which have no lock-step threads, batches cost 0-10 %.
/// 	param MergedRows true: for_each_candidate visits the cells of a row along x that follow each
///         other in memory as one range (see there); false: cell by cell. Same candidates in the
///         same order either way.
template <int Batch = 0, bool MergedRows = true>
struct visit_tuning {
  static_assert(Batch >= 0 && Batch <= 64, "twophase_sph: the neighbour batch must be in [0, 64]");
  static constexpr int batch = Batch;
  static constexpr bool merged_rows = MergedRows;
};

template <int Dim, class Real, class Visits = visit_tuning<>>
struct cell_list_view {
  using visits = Visits;
  cell_grid<Dim, Real> grid;
  const std::uint32_t* cell_begin;  ///< first particle of each cell (row-major cell index)
  const std::uint32_t* cell_end;    ///< one past the last particle of each cell
  const Real* x[Dim];               ///< sorted particle positions, one array per axis
  Real support2;                    ///< squared support radius

  TWOPHASE_SPH_FORCEINLINE vec<Dim, Real> position(int b) const {
    vec<Dim, Real> p;
    for (int d = 0; d < Dim; ++d) p[d] = x[d][b];
    return p;
  }

  /// Calls fn(b, r_ab, r2) for every candidate b (no distance test) in the cells around x_a that
  /// can hold a neighbour: of the (2 reach + 1)^Dim cells around x_a's own, the rows along x whose
  /// (y, z) distance from x_a is below the support, and in each row the cells whose x distance is
  /// below the support left by that row (trimmed with grid.slack, so round-off never hides a
  /// neighbour). Cells are visited in the order (z, y, x) of their offsets and, inside a cell, in
  /// memory order; the neighbours (r2 < support²) are therefore visited in the same order as a
  /// plain loop over all the cells, bit for bit.
  ///
  /// With Visits::merged_rows (the default), the cells of a row along x whose particle
  /// ranges follow each other in memory (linear order, no appended ghosts between them) are
  /// visited as one range: one loop per row instead of one per cell, the same candidates in the
  /// same order (so bit-identical sums); cells that are not adjacent in memory (Morton order,
  /// ghosts appended by the halo exchange, a periodic wrap along x) stay separate ranges.
  template <class Fn>
  TWOPHASE_SPH_FORCEINLINE void for_each_candidate(const vec<Dim, Real>& x_a, Fn&& fn) const {
    using std::floor;
    using std::sqrt;
    const ivec<Dim> ca = grid.cell_of(x_a);
    const int k = grid.reach;
    const int zlo = Dim == 3 ? -k : 0, zhi = Dim == 3 ? k : 0;
    for (int oz = zlo; oz <= zhi; ++oz) {
      for (int oy = -k; oy <= k; ++oy) {
        // the row's cells along y and z (the same for all its cells along x), and the squared
        // distance from x_a to the row (each gap less the slack, so never more than the truth)
        ivec<Dim> cb;
        Real shift[Dim];
        Real gap2 = Real(0);
        bool inside = true;
        const int off[3] = {0, oy, oz};
        for (int d = 1; d < Dim; ++d) {
          int c = ca[d] + off[d];
          const Real gap = off[d] > 0 ? grid.lower_face(d, c) - x_a[d]
                                      : (off[d] < 0 ? x_a[d] - grid.lower_face(d, c + 1) : Real(0));
          const Real g = gap - grid.slack[d];
          if (g > Real(0)) gap2 += g * g;
          shift[d] = Real(0);
          if (c < 0) {
            if (!grid.box.periodic[d]) {
              inside = false;
              break;
            }
            c += grid.n[d];
            shift[d] = grid.box.length(d);  // b's image sits one period below: r_ab grows by L
          } else if (c >= grid.n[d]) {
            if (!grid.box.periodic[d]) {
              inside = false;
              break;
            }
            c -= grid.n[d];
            shift[d] = -grid.box.length(d);
          }
          cb[d] = c;
        }
        if (!inside || !(gap2 < support2)) continue;
        // the row's cells along x within the support left: |x_b − x_a| < w
        const Real w = sqrt(support2 - gap2) + grid.slack[0];
        int xlo = int(floor((x_a[0] - w - grid.box.lo[0]) * grid.inv_cell_size[0])) - ca[0];
        int xhi = int(floor((x_a[0] + w - grid.box.lo[0]) * grid.inv_cell_size[0])) - ca[0];
        xlo = xlo < -k ? -k : xlo;
        xhi = xhi > k ? k : xhi;
        // Those cells, then a sentinel step (ox = xhi + 1) that only flushes. A range
        // [run_begin, run_end) grows while the next non-empty cell starts where it ends (with the
        // same periodic shift), and is visited when it cannot grow: one loop body, no arrays, so
        // nothing of this bookkeeping lives in local memory on a GPU.
        std::uint32_t run_begin = 0, run_end = 0;
        Real run_shift = Real(0);
        for (int ox = xlo; ox <= xhi + 1; ++ox) {
          std::uint32_t b0 = 0, e0 = 0;
          Real sx = Real(0);
          if (ox <= xhi) {
            int c = ca[0] + ox;
            bool in_x = true;
            if (c < 0) {
              in_x = grid.box.periodic[0];
              c += grid.n[0];
              sx = grid.box.length(0);
            } else if (c >= grid.n[0]) {
              in_x = grid.box.periodic[0];
              c -= grid.n[0];
              sx = -grid.box.length(0);
            }
            if (!in_x) continue;
            cb[0] = c;
            const unsigned cell = grid.linear_index(cb);
            b0 = cell_begin[cell], e0 = cell_end[cell];
            if (b0 >= e0) continue;  // empty: neither extends nor breaks the range
            if constexpr (Visits::merged_rows) {
              if (run_end == b0 && run_shift == sx && run_begin < run_end) {
                run_end = e0;
                continue;
              }
            }
          }
          shift[0] = run_shift;
          for (std::uint32_t b = run_begin; b < run_end; ++b) {
            vec<Dim, Real> r_ab;
            for (int d = 0; d < Dim; ++d) r_ab[d] = (x_a[d] - x[d][b]) + shift[d];
            fn(int(b), r_ab, norm2<Dim, Real>(r_ab));
          }
          run_begin = b0, run_end = e0, run_shift = sx;
        }
      }
    }
  }

  /// Calls fn(b, r_ab, r2) for every neighbour b of x_a (r2 < support²), in candidate order,
  /// batched by Visits::batch (see the file comment).
  template <class Fn>
  TWOPHASE_SPH_FORCEINLINE void for_each_neighbour(const vec<Dim, Real>& x_a, Fn&& fn) const {
    for_each_neighbour_batched<Visits::batch>(x_a, fn);
  }

  /// for_each_neighbour with an explicit batch size (0: fn runs at each hit of the candidate loop).
  template <int Batch, class Fn>
  TWOPHASE_SPH_FORCEINLINE void for_each_neighbour_batched(const vec<Dim, Real>& x_a, Fn&& fn) const {
    static_assert(Batch >= 0 && Batch <= 64, "twophase_sph: the neighbour batch must be in [0, 64]");
    const Real s2 = support2;
    if constexpr (Batch == 0) {
      for_each_candidate(x_a, [&](int b, const vec<Dim, Real>& r_ab, Real r2) {
        if (r2 < s2) fn(b, r_ab, r2);
      });
    } else {
      int hit[Batch];
      Real r[Batch][Dim];
      Real q[Batch];
      int n = 0;
      auto flush = [&] {
        for (int k = 0; k < n; ++k) {
          vec<Dim, Real> r_ab;
          for (int d = 0; d < Dim; ++d) r_ab[d] = r[k][d];
          fn(hit[k], r_ab, q[k]);
        }
        n = 0;
      };
      for_each_candidate(x_a, [&](int b, const vec<Dim, Real>& r_ab, Real r2) {
        if (r2 < s2) {
          hit[n] = b;
          for (int d = 0; d < Dim; ++d) r[n][d] = r_ab[d];
          q[n] = r2;
          ++n;
        }
#if TWOPHASE_SPH_DEVICE_PASS
        if (__any_sync(__activemask(), n == Batch)) flush();  // the warp runs its pair work together
#else
        if (n == Batch) flush();
#endif
      });
      flush();
    }
  }
};

}  // namespace twophase_sph::neighbours

namespace twophase_sph {
struct neighbour_visits_key {};
/// Selects how a physics' neighbour loops visit candidates (neighbours::visit_tuning): a batch of
/// B hits per thread (default 0) and merged rows (default true). Results do not depend on it.
template <int Batch = 0, bool MergedRows = true>
struct neighbour_visits : option<neighbour_visits_key, neighbours::visit_tuning<Batch, MergedRows>> {};
}  // namespace twophase_sph
