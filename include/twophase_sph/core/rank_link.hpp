/// \file rank_link.hpp
/// \brief What a simulation asks of the rank it runs on when it is one part of a decomposed run.
///
/// A simulation with no link attached is a single process and never looks at this. The MPI
/// halo exchange (mpi/halo_exchange.hpp) implements it; the interface itself needs no MPI, so the
/// simulations compile without it.
#pragma once

#include "twophase_sph/core/errors.hpp"

#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

namespace twophase_sph {

/// The simulation's side of a domain decomposition.
/// \tparam Set the particle_set type of the simulation (its fields and memory space).
///
/// Contract, as the simulations use it:
/// - `exchange(particles)` runs before every neighbour build: it drops the ghosts of the last
///   exchange, sends the owned particles that left this rank's sub-domain to their new owners,
///   takes in the ones that arrived, and appends fresh ghost copies of the neighbours' particles
///   within the halo. Every rank calls it at the same points (it is collective).
/// - `follow(permutation)` runs after the build's reorder, so that `ghosts()` stays aligned.
/// - `ghosts()` is one byte per particle in the set's memory space (1 = ghost), or nullptr when
///   the set holds no ghosts; reductions (Δt, health, observables) skip the ghosts.
/// - `max_all` and `any_all` are collective reductions over every rank.
///
/// A link that `overlaps()` also offers the exchange in two halves, so that the simulation can
/// work on its interior while the ghosts travel (core/overlapped_evaluation.hpp):
/// - `start_exchange(particles)`: what exchange() does up to sending the ghost copies, which it
///   only starts; the set then holds the owned particles alone;
/// - `split_interior(particles, count, rings, interior, border)`: the indices, among particles
///   [0, count), of those whose cell column and the `rings` columns on each side belong to this
///   rank (their neighbourhood `rings` supports deep holds no ghost), and of the others;
/// - `progress()`: lets the transfer advance (called between parts of the interior work);
/// - `finish_exchange()`: waits for the ghosts and returns them (in arrival order);
/// - `ghosts_appended(owned, size)`: particles [owned, size) of the set are now those ghosts.
template <class Set>
class rank_link {
 public:
  using index_vector = typename Set::template vector_type<std::uint32_t>;
  virtual ~rank_link() = default;
  virtual void exchange(Set& particles) = 0;
  virtual void follow(const index_vector& permutation) = 0;
  [[nodiscard]] virtual const std::uint8_t* ghosts() const = 0;
  [[nodiscard]] virtual bool overlaps() const = 0;
  virtual void start_exchange(Set& particles) = 0;
  virtual void split_interior(const Set& particles, int count, int rings, index_vector& interior,
                              index_vector& border) = 0;
  virtual void progress() = 0;
  [[nodiscard]] virtual Set finish_exchange() = 0;
  virtual void ghosts_appended(int owned, int size) = 0;
  /// Replaces each of `values[0..n)` by its largest value over every rank.
  virtual void max_all(double* values, int n) const = 0;
  /// True on every rank when `local` is true on any.
  [[nodiscard]] virtual bool any_all(bool local) const = 0;
};

/// Runs `check` (which throws blow_up_error on a bad particle) so that every rank of a decomposed
/// run stops together: the rank that found the problem rethrows its own diagnostic, the others
/// throw one that points to it. Without a link it simply runs `check`.
template <class Link, class Check>
void check_on_every_rank(const Link* link, long step, double time, Check&& check) {
  if (link == nullptr) {
    check();
    return;
  }
  std::string what;
  bool failed = false;
  try {
    check();
  } catch (const blow_up_error& e) {
    failed = true;
    what = e.what();
  }
  if (!link->any_all(failed)) return;
  if (failed) throw blow_up_error(what);
  std::ostringstream os;
  os << "twophase_sph: run stopped at step " << step << ", time " << time
     << " s: another rank found a bad particle (its message names it); the last snapshot written before this "
        "step is the last good one";
  throw blow_up_error(os.str());
}

/// Runs `build()` (a cell build) so that a std::runtime_error from it (a particle outside the
/// domain or not finite) becomes a blow_up_error that stops every rank.
template <class Link, class Build>
void build_or_stop_every_rank(const Link* link, long step, double time, Build&& build) {
  check_on_every_rank(link, step + 1, time, [&] {
    try {
      build();
    } catch (const std::runtime_error& e) {
      std::ostringstream os;
      os << "twophase_sph: run stopped at step " << step + 1 << " (during its force evaluations), time " << time
         << " s: " << e.what() << "; the last snapshot written before this step is the last good one";
      throw blow_up_error(os.str());
    }
  });
}

/// The neighbour build of a simulation step, decomposed or not: the link's exchange (when
/// there is a link), `cells.build(particles, box, support)` with any error turned into a
/// blow_up_error that stops every rank, then the link follows the build's reorder.
template <class Link, class Cells, class Set, class Box, class Real>
void build_cells_on_every_rank(Link* link, Cells& cells, Set& particles, const Box& box, Real support, long step,
                               double time) {
  if (link) link->exchange(particles);
  build_or_stop_every_rank(link, step, time, [&] { cells.build(particles, box, support); });
  if (link) link->follow(cells.permutation());
}

}  // namespace twophase_sph
