/// \file observables.hpp
/// \brief Observables of the owned particles of every rank, combined: sums add, extremes take
///        the extreme, counts add.
#pragma once

#include "twophase_sph/driver/diagnostics.hpp"
#include "twophase_sph/mpi/communicator.hpp"

namespace twophase_sph::mpi {

/// Single-phase observables of the whole run from each rank's own.
template <class Real>
fluid_observables<Real> combine_over_ranks(const communicator& comm, const fluid_observables<Real>& o) {
  double sums[2] = {double(o.mass), double(o.kinetic_energy)};
  double maxima[3] = {double(o.front), double(o.top), double(o.max_speed)};
  long count = o.count;
  comm.sum_all(sums, 2);
  comm.max_all(maxima, 3);
  comm.sum_all(&count, 1);
  fluid_observables<Real> g;
  g.mass = Real(sums[0]);
  g.kinetic_energy = Real(sums[1]);
  g.front = Real(maxima[0]);
  g.top = Real(maxima[1]);
  g.max_speed = Real(maxima[2]);
  g.count = count;
  return g;
}

/// Two-phase observables of the whole run from each rank's own.
inline two_phase_observables combine_over_ranks(const communicator& comm, const two_phase_observables& o) {
  double sums[4] = {o.water_mass, o.sediment_volume, o.volume, o.kinetic_energy};
  double maxima[5] = {o.max_speed, o.max_sediment_speed, o.alpha_max, o.top, -o.alpha_min};
  long count = o.count;
  comm.sum_all(sums, 4);
  comm.max_all(maxima, 5);
  comm.sum_all(&count, 1);
  two_phase_observables g;
  g.water_mass = sums[0];
  g.sediment_volume = sums[1];
  g.volume = sums[2];
  g.kinetic_energy = sums[3];
  g.max_speed = maxima[0];
  g.max_sediment_speed = maxima[1];
  g.alpha_max = maxima[2];
  g.top = maxima[3];
  g.alpha_min = -maxima[4];
  g.count = count;
  return g;
}

}  // namespace twophase_sph::mpi
