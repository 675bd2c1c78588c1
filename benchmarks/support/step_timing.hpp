// step_timing.hpp: the timing of full simulation steps shared by the benchmark executables
// (dam_break_3d_benchmark, scaling_benchmark). Not part of the library.
//
// time_steps(sim, warmup, steps):
//   1. runs `warmup` steps;
//   2. counts the pairs of the current state once (one cell-list build and sweep: real pairs
//      within the support, self excluded, and candidate pairs checked in the neighbouring cells);
//   3. runs `steps` steps with phase timing on (the device is synchronised at each phase
//      boundary) and keeps the per-phase seconds;
//   4. runs `steps` more steps without it, synchronised before and after: the headline time
//      (with repeats > 1, that many such runs one after another, and the fastest is kept: on a
//      shared host the best of several runs is the least disturbed one).
// Interactions per second count the pairs once per force evaluation (two per step).
#pragma once

#include <twophase_sph/core/execution.hpp>
#include <twophase_sph/core/vector.hpp>
#include <twophase_sph/neighbours/cell_list.hpp>
#include <twophase_sph/simulation.hpp>

#include <thrust/device_vector.h>
#include <thrust/execution_policy.h>
#include <thrust/for_each.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/reduce.h>

#include <chrono>
#include <cstddef>
#include <ctime>

namespace twophase_sph_bench {

// Functor at namespace scope: nvcc cannot launch kernels on types local to a function.
template <int Dim, class Real>
struct count_pairs {
  twophase_sph::neighbours::cell_list_view<Dim, Real> cells;
  unsigned long long* real;
  unsigned long long* checked;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int a) const {
    unsigned long long r = 0, c = 0;
    const Real s2 = cells.support2;
    cells.for_each_candidate(cells.position(a), [&](int, const twophase_sph::vec<Dim, Real>&, Real r2) {
      ++c;
      r += r2 < s2 ? 1 : 0;
    });
    real[a] = r;
    checked[a] = c;
  }
};

/// Pairs of one force evaluation: real (within the support, self excluded) and checked
/// (candidates visited in the neighbouring cells, self included).
struct pair_counts {
  double real = 0, checked = 0;
};

/// Counts the pairs of the simulation's current state with a cell list of its own, with the
/// simulation's cells per support radius (the build sorts the particles by cell, as the
/// simulation's own rebuild at the next step does).
template <int Dim, class Real, class Physics, class Space>
pair_counts count_pairs_of(twophase_sph::simulation<Dim, Real, Physics, Space>& sim) {
  const int n = sim.particles().size();
  thrust::device_vector<unsigned long long> real(n), checked(n);
  {
    twophase_sph::neighbours::cell_list<Dim, Real, typename Physics::cell_order, Space> cl;
    cl.cells_per_support(sim.params().cells_per_support);
    cl.build(sim.particles(), sim.domain(), sim.kernel().support_radius());
    thrust::for_each(thrust::device, thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(n),
                     count_pairs<Dim, Real>{cl.view(sim.particles()), thrust::raw_pointer_cast(real.data()),
                                            thrust::raw_pointer_cast(checked.data())});
  }
  pair_counts p;
  p.real = double(thrust::reduce(real.begin(), real.end(), 0ull)) - n;  // minus self
  p.checked = double(thrust::reduce(checked.begin(), checked.end(), 0ull));
  return p;
}

/// Seconds per phase, summed over the phase-timed steps.
struct phase_seconds {
  double neighbours = 0, rates = 0, dt = 0, integrate = 0, filter = 0, health = 0;
};

/// The measurements of one configuration (see the file comment).
struct step_timing {
  int n = 0;              ///< particles (fluid and wall)
  int steps = 0;          ///< timed steps (each of the two runs)
  double sim_time = 0;    ///< simulated seconds covered by the timed run
  double wall = 0;        ///< wall seconds of the timed run (no phase timing)
  double cpu = 0;         ///< process CPU seconds (all threads) during that run
  pair_counts pairs;      ///< pairs of one force evaluation, after the warm-up
  phase_seconds phases;   ///< the phase-timed run, summed over its steps
  std::size_t bytes = 0;  ///< device bytes held by the simulation (after the runs)

  double seconds_per_step() const { return wall / steps; }
  double particle_steps_per_s() const { return double(n) * steps / wall; }
  double evaluations_per_s() const { return 2.0 * steps / wall; }
  double real_interactions_per_s() const { return pairs.real * evaluations_per_s(); }
  double checked_interactions_per_s() const { return pairs.checked * evaluations_per_s(); }
  double neighbours_per_particle() const { return pairs.real / n; }
  double bytes_per_particle() const { return double(bytes) / n; }
  /// CPU seconds per wall second of the timed run: about the thread count on a quiet host
  /// (OpenMP, passive waits), less when other processes took the cores.
  double cpu_per_wall() const { return cpu / wall; }
  /// Seconds per step of each phase.
  phase_seconds phases_per_step() const {
    return {phases.neighbours / steps, phases.rates / steps,  phases.dt / steps,
            phases.integrate / steps,  phases.filter / steps, phases.health / steps};
  }
};

/// Times `steps` full steps of `sim` after `warmup` steps (see the file comment).
template <int Dim, class Real, class Physics, class Space>
step_timing time_steps(twophase_sph::simulation<Dim, Real, Physics, Space>& sim, int warmup, int steps,
                       int repeats = 1) {
  step_timing t;
  t.steps = steps;
  for (int s = 0; s < warmup; ++s) sim.step();
  t.n = sim.particles().size();
  t.pairs = count_pairs_of(sim);
  sim.enable_phase_timing(true);
  for (int s = 0; s < steps; ++s) sim.step();
  const auto& ph = sim.phases();
  t.phases = {ph.neighbours, ph.rates, ph.dt, ph.integrate, ph.filter, ph.health};
  sim.enable_phase_timing(false);
  for (int r = 0; r < repeats; ++r) {
    twophase_sph::synchronize();
    const double t0 = double(sim.time());
    const std::clock_t c0 = std::clock();
    const auto a = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) sim.step();
    twophase_sph::synchronize();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    if (r == 0 || wall < t.wall) {
      t.wall = wall;
      t.cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
      t.sim_time = double(sim.time()) - t0;
    }
  }
  t.bytes = sim.memory_bytes();
  return t;
}

}  // namespace twophase_sph_bench
