/// \file overlapped_evaluation.hpp
/// \brief One force evaluation of a simulation (neighbour build, pressure, optional stress
///        pass, rates), single-process or one rank of a decomposed run; with a link that
///        overlaps, the interior is computed while the ghosts travel.
///
/// Overlapped order on a rank (the link's start_exchange has migrated particles and started
/// the ghost transfer):
///   1. build the cells of the owned particles; split them into interior and border (interior:
///      the particle's cell column and the `rings` columns on each side are this rank's, so no
///      ghost is within `rings` supports);
///   2. pressure of the owned particles; stress pass (if any) of the 1-ring interior, rates of
///      the interior (2 rings with a stress pass, 1 without), in parts with progress() between;
///   3. wait for the ghosts, sort them into their cells after the owned ones
///      (cell_list::append_sorted: ghost cells are other ranks' columns, so every cell lists the
///      same particles in the same order as a build of owned + ghosts would);
///   4. pressure of the ghosts, stress pass of the border and the ghosts, rates of the border.
/// Every owned particle gets the same sums in the same order as without overlap, so the two
/// schedules give the same results bit for bit. The ghosts' rates are not computed (their
/// values are never used: the next exchange drops the ghosts).
#pragma once

#include "twophase_sph/core/particle_selection.hpp"
#include "twophase_sph/core/rank_link.hpp"

#include <thrust/memory.h>

#include <utility>

namespace twophase_sph {

/// Index lists of an overlapped evaluation (empty, and costing no memory, when unused).
/// \tparam IndexVector the particle set's vector of std::uint32_t.
template <class IndexVector>
struct overlap_buffers {
  IndexVector interior, border;                ///< rates pass
  IndexVector stress_interior, stress_border;  ///< stress pass (1 ring)
};

namespace detail {
template <class IndexVector>
particle_selection selection_of(const IndexVector& v) {
  return particle_selection::list(thrust::raw_pointer_cast(v.data()), int(v.size()));
}
/// Parts of the interior work between two progress() calls of the link.
inline constexpr int interior_parts = 4;
}  // namespace detail

/// One force evaluation.
/// \tparam HasStress true when `stress` is a pass whose results `rates` reads at the neighbours
///         (SPS or two-phase stress): the ghosts are then two supports deep and the rates
///         interior two rings.
/// \param link     the rank's link, or nullptr for a single process
/// \param cells    the cell_list (build, append_sorted, permutation)
/// \param built    called once after the neighbour build (e.g. to time it)
/// \param pressure, stress, rates  callables taking a particle_selection: the per-particle
///        passes (each makes its own views, as the set may have grown); `stress` is never
///        called when HasStress is false
template <bool HasStress, class Link, class Cells, class Set, class Box, class Real, class IndexVector, class Built,
          class Pressure, class Stress, class Rates>
void evaluate_on_every_rank(Link* link, Cells& cells, Set& particles, const Box& box, Real support, long step,
                            double time, overlap_buffers<IndexVector>& buffers, Built&& built, Pressure&& pressure,
                            Stress&& stress, Rates&& rates) {
  if (link == nullptr || !link->overlaps()) {
    build_cells_on_every_rank(link, cells, particles, box, support, step, time);
    built();
    const auto all = particle_selection::range(0, particles.size());
    pressure(all);
    if constexpr (HasStress) stress(all);
    rates(all);
    return;
  }
  link->start_exchange(particles);
  try {
    build_or_stop_every_rank(link, step, time, [&] { cells.build(particles, box, support); });
  } catch (...) {
    (void)link->finish_exchange();  // every rank stops here together: complete the transfer first
    throw;
  }
  built();
  const int owned = particles.size();
  constexpr int rings = HasStress ? 2 : 1;
  link->split_interior(particles, owned, rings, buffers.interior, buffers.border);
  if constexpr (HasStress) link->split_interior(particles, owned, 1, buffers.stress_interior, buffers.stress_border);
  pressure(particle_selection::range(0, owned));
  if constexpr (HasStress) {
    const auto s = detail::selection_of(buffers.stress_interior);
    for (int k = 0; k < detail::interior_parts; ++k) {
      stress(s.part(k, detail::interior_parts));
      link->progress();
    }
  }
  const auto interior = detail::selection_of(buffers.interior);
  for (int k = 0; k < detail::interior_parts; ++k) {
    rates(interior.part(k, detail::interior_parts));
    link->progress();
  }
  Set ghosts = link->finish_exchange();
  build_or_stop_every_rank(link, step, time, [&] { cells.append_sorted(particles, std::move(ghosts), box); });
  link->ghosts_appended(owned, particles.size());
  const auto tail = particle_selection::range(owned, particles.size() - owned);
  pressure(tail);
  if constexpr (HasStress) {
    stress(detail::selection_of(buffers.stress_border));
    stress(tail);
  }
  rates(detail::selection_of(buffers.border));
}

}  // namespace twophase_sph
