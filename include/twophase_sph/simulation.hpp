/// \file simulation.hpp
/// \brief The loop: neighbours → pressure → rates → integrate (two force evaluations per step)
///        → optional density filter → health check. Observers and output run between steps.
#pragma once

#include "twophase_sph/boundaries/dynamic_boundary.hpp"
#include "twophase_sph/closures/tait.hpp"
#include "twophase_sph/core/execution.hpp"
#include "twophase_sph/core/particle_set.hpp"
#include "twophase_sph/core/overlapped_evaluation.hpp"
#include "twophase_sph/core/rank_link.hpp"
#include "twophase_sph/integrators/time_step.hpp"
#include "twophase_sph/neighbours/cell_list.hpp"
#include "twophase_sph/operators/sps_stress.hpp"
#include "twophase_sph/operators/wcsph_rates.hpp"
#include "twophase_sph/scenes/scene.hpp"
#include "twophase_sph/simulation_diagnostics.hpp"

#include <thrust/copy.h>
#include <thrust/for_each.h>
#include <thrust/iterator/counting_iterator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace twophase_sph {

namespace detail {
// Stage functors at namespace scope: nvcc cannot launch kernels on private nested types.
template <class View, class Real, class Integrator>
struct predict_op {
  View v;
  Real dt;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int i) const { Integrator::predict(v, i, dt); }
};
template <class View, class Real, class Integrator>
struct correct_op {
  View v;
  Real dt;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int i) const { Integrator::correct(v, i, dt); }
};
template <class View, class Real>
struct copy_density {
  View v;
  const Real* src;
  TWOPHASE_SPH_HOST_DEVICE void operator()(int i) const { ref<fields::density>(v, i) = src[i]; }
};
}  // namespace detail

/// Run-time parameters of a simulation with physics P (defaults in brackets).
template <int Dim, class Real, class Physics>
struct simulation_parameters {
  Real h_over_dx = Real(1.3);  ///< smoothing length over lattice spacing [1.3, GPUSPH's default]
  typename closures::tait<Real>::params eos{};
  typename Physics::template viscosity<Dim, Real>::params viscosity{};
  typename Physics::template density_diffusion<Dim, Real>::params diffusion{};
  /// Turbulence parameters (for SPS the filter width Δ is the scene's dx, given in a closure_context).
  typename Physics::template turbulence<Dim, Real>::params turbulence{};
  vec<Dim, Real> body_force = vec<Dim, Real>::Zero();  ///< added to gravity (per unit mass)
  Real cfl = Real(0.2);        ///< Courant factor of the adaptive step [0.2]
  Real fixed_dt = Real(0);     ///< > 0: use this Δt instead of the adaptive one
  int filter_period = 30;      ///< steps between density filters (if the physics has one)
  /// Sort the particles of each cell by id (neighbours::cell_list::order_ties_by_id): results
  /// then do not depend on the history of the memory order, so a decomposed run equals the
  /// single-process run bit for bit [false: the cheaper 32-bit sort].
  bool order_ties_by_id = false;
  /// Cells per support radius of the neighbour search (neighbours::cell_grid): 1 or 2. With 2 the
  /// search tests about 1.8× (3D) fewer candidates and holds 2^Dim times more cell ranges; results
  /// agree with 1 to round-off (sums within a cell run in another order) [1]
  int cells_per_support = 1;

  void validate() const {
    auto bad = [](const std::string& what) { throw std::invalid_argument("twophase_sph: parameter " + what); };
    if (!(h_over_dx >= Real(1) && h_over_dx <= Real(3))) bad("h_over_dx must be in [1, 3]");
    if (!(eos.rho0 > Real(0))) bad("eos.rho0 must be positive");
    if (!(eos.c0 > Real(0))) bad("eos.c0 (sound speed) must be positive");
    if (!(eos.xi >= Real(1))) bad("eos.xi must be >= 1");
    if (!(cfl > Real(0) && cfl <= Real(1))) bad("cfl must be in (0, 1]");
    if (!(fixed_dt >= Real(0))) bad("fixed_dt must be >= 0 (0 = adaptive)");
    if (filter_period < 1) bad("filter_period must be >= 1");
    if (cells_per_support < 1 || cells_per_support > 2) bad("cells_per_support must be 1 or 2");
  }
};

/// A weakly-compressible SPH simulation.
/// \tparam Dim 2 or 3. \tparam Real float or double.
/// \tparam Physics single_phase<...> (physics/single_phase.hpp) or two_phase<...>
///         (physics/two_phase.hpp; its simulation is in two_phase_simulation.hpp).
/// \tparam Space memory::device (thrust's device system, default) or memory::host.
template <int Dim, class Real, class Physics, class Space = memory::device, bool TwoPhase = Physics::is_two_phase>
class simulation {
  static_assert(!TwoPhase, "twophase_sph: a two_phase simulation needs #include <twophase_sph/two_phase_simulation.hpp>");

 public:
  using field_types = typename Physics::field_types;
  using set_type = particle_set<Dim, Real, field_types, Space>;
  using host_set = particle_set<Dim, Real, field_types, memory::host>;
  using kernel_type = typename Physics::template kernel<Dim, Real>;
  using viscosity_type = typename Physics::template viscosity<Dim, Real>;
  using diffusion_type = typename Physics::template density_diffusion<Dim, Real>;
  using turbulence_type = typename Physics::template turbulence<Dim, Real>;
  using integrator_type = typename Physics::integrator;
  using parameters = simulation_parameters<Dim, Real, Physics>;

  simulation(const scenes::scene<Dim, Real>& s, const parameters& p)
      : simulation(initial_state(s, p), s, p, Real(0), 0, Real(0)) {}

  /// The particles of scene `s` at t = 0 as this simulation sets them up (hydrostatic density
  /// below s.surface_level, mass ρ0 dx^Dim, id = index in the scene), on the host.
  /// \param part_of_scene true when `s` is a part of a scene validated as a whole (a rank's
  ///        slab, which may hold no fluid): only the parameters are validated then.
  static host_set initial_state(const scenes::scene<Dim, Real>& s, const parameters& p, bool part_of_scene = false) {
    if (part_of_scene) p.validate();
    else validated(s, p);
    const closures::tait<Real> eos(p.eos);
    const int n = s.size();
    host_set host(n);
    const Real g = std::sqrt(norm2<Dim, Real>(s.gravity));
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < Dim; ++d) {
        host.template component<fields::position>(d)[i] = s.position[i][d];
        host.template component<fields::velocity>(d)[i] = s.velocity[i][d];
      }
      const Real depth = std::max(Real(0), s.surface_level - s.position[i][Dim - 1]);
      host.template component<fields::density>()[i] = eos.density(p.eos.rho0 * g * depth);
      host.template component<fields::mass>()[i] = p.eos.rho0 * std::pow(s.dx, Real(Dim));
      host.template component<fields::kind>()[i] = s.kind[i];
      host.template component<fields::id>()[i] = std::uint32_t(i);
      if constexpr (has_field_v<fields::wall_distance, field_types>) {
        const bool have = s.wall_distance.size() == std::size_t(n);
        host.template component<fields::wall_distance>()[i] = have ? s.wall_distance[i] : Real(0);
        for (int d = 0; d < Dim; ++d)
          host.template component<fields::wall_normal>(d)[i] = have ? s.wall_normal[i][d] : Real(0);
      }
    }
    if constexpr (has_field_v<fields::wall_distance, field_types>) {
      if (s.wall_distance.size() != std::size_t(n) && s.count(fields::particle_kind::wall) > 0)
        throw std::invalid_argument(
            "twophase_sph: this viscosity needs the wall geometry of the scene (scene::measure_walls_against)");
    }
    return host;
  }

  /// Restarts from a saved state (see checkpoints in io/): time, step and every field.
  simulation(const host_set& state, const scenes::scene<Dim, Real>& s, const parameters& p, Real time, long step,
             Real last_dt)
      : prm_(validated(s, p)), box_(s.box), gravity_(s.gravity + p.body_force), kernel_(p.h_over_dx * s.dx),
        eos_(p.eos), dx_(s.dx), time_(time), step_(step), dt_(last_dt) {
    cells_.order_ties_by_id(prm_.order_ties_by_id);
    cells_.cells_per_support(prm_.cells_per_support);
    particles_.assign(state);
    prepare();
  }

  using link_type = rank_link<set_type>;
  /// Makes this simulation one rank of a decomposed run (mpi/distributed_simulation.hpp does
  /// this); nullptr detaches. The link must outlive the simulation's use of it.
  void attach(link_type* link) { link_ = link; }
  /// 1 per ghost particle (device memory when Space is memory::device), or nullptr.
  const std::uint8_t* ghost_flags() const { return link_ ? link_->ghosts() : nullptr; }

  /// One full step: F^n (sets Δt), predictor, F^{n+½}, corrector, filter, health check.
  void step() {
    if (timing_) {  // time spent between steps (observers, output) is not counted
      synchronize();
      last_mark_ = std::chrono::steady_clock::now();
    }
    evaluate_rates();
    mark(phase_.dt);
    const Real dt = next_dt();
    auto v = particles_.view();
    for_each_particle(detail::predict_op<view_type, Real, integrator_type>{v, dt});
    for_each_particle(boundaries::wall_density_floor<view_type, Real>{v, eos_.prm.rho0});
    mark(phase_.integrate);
    evaluate_rates();
    v = particles_.view();
    for_each_particle(detail::correct_op<view_type, Real, integrator_type>{v, dt});
    for_each_particle(boundaries::wall_density_floor<view_type, Real>{v, eos_.prm.rho0});
    mark(phase_.integrate);
    ++step_;
    time_ += dt;
    dt_ = dt;
    if constexpr (Physics::density_filter::enabled) {
      if (step_ % prm_.filter_period == 0) apply_shepard();
      mark(phase_.filter);
    }
    // runaway: density beyond a factor 2 of ρ0, or speed above the numerical sound speed
    check_on_every_rank(link_, step_, double(time_), [&] {
      check_health(Space::policy(scratch_), particles_, box_, step_, time_, Real(0.5) * eos_.prm.rho0,
                   Real(2) * eos_.prm.rho0, eos_.prm.c0, ghost_flags());
    });
    mark(phase_.health);
  }

  /// Wall seconds spent in each phase (only measured after enable_phase_timing(true), which
  /// synchronises the device at each phase boundary and so costs a little).
  struct phase_times {
    double neighbours = 0, rates = 0, dt = 0, integrate = 0, filter = 0, health = 0;
    double total() const { return neighbours + rates + dt + integrate + filter + health; }
  };
  void enable_phase_timing(bool on) {
    timing_ = on;
    phase_ = {};
    if (on) {
      synchronize();
      last_mark_ = std::chrono::steady_clock::now();
    }
  }
  const phase_times& phases() const { return phase_; }

  /// Advances until time() ≥ t_end, calling observer(*this) after every step.
  template <class Observer>
  void run_until(Real t_end, Observer&& observer) {
    while (time_ < t_end) {
      step();
      observer(*this);
    }
  }
  void run_until(Real t_end) {
    run_until(t_end, [](const simulation&) {});
  }

  Real time() const { return time_; }
  long step_count() const { return step_; }
  Real last_dt() const { return dt_; }
  Real dx() const { return dx_; }
  const kernel_type& kernel() const { return kernel_; }
  const closures::tait<Real>& eos() const { return eos_; }
  const parameters& params() const { return prm_; }
  const neighbours::domain<Dim, Real>& domain() const { return box_; }
  const set_type& particles() const { return particles_; }
  set_type& particles() { return particles_; }
  /// A host copy of every field (for output and observers).
  host_set host_copy() const { return host_set(particles_); }
  /// Fluid mass, kinetic energy, front position, largest speed (thrust reductions).
  fluid_observables<Real> observe() const {
    auto v = const_cast<set_type&>(particles_).view();
    return reduce_observables<Real>(Space::policy(scratch_), v, particles_.size(), ghost_flags());
  }
  /// Device bytes held: fields + reorder scratch + cell list.
  std::size_t memory_bytes() const { return particles_.memory_bytes() + cells_.memory_bytes(); }

 private:
  using view_type = typename set_type::view_type;
  using cells_view_type = neighbours::cell_list_view<Dim, Real, typename Physics::neighbour_visits>;
  using launch_type = typename Physics::pass_launch;  // launch_bounds of the per-particle passes

  static const parameters& validated(const scenes::scene<Dim, Real>& s, const parameters& p) {
    s.validate();
    p.validate();
    return p;
  }

  template <class F>
  void for_each_particle(const F& f) {
    for_each_selected<launch_type>(Space::policy(), particle_selection::range(0, particles_.size()), f);
  }

  void prepare() {
    rebuild();
    for_each_particle(operators::update_pressure<view_type, Real>{particles_.view(), eos_});
    check_device("simulation setup");
  }

  void rebuild() {
    build_cells_on_every_rank(link_, cells_, particles_, box_, kernel_.support_radius(), step_, double(time_));
  }

  /// Adds the wall time since the last mark to `slot` (when phase timing is on).
  void mark(double& slot) {
    if (!timing_) return;
    synchronize();
    const auto now = std::chrono::steady_clock::now();
    slot += std::chrono::duration<double>(now - last_mark_).count();
    last_mark_ = now;
  }

  /// Neighbour build, pressure, SPS stress (when enabled) and rates of every particle
  /// (core/overlapped_evaluation.hpp: the same sums, overlapped with the halo exchange on a rank
  /// of a decomposed run).
  void evaluate_rates() {
    const viscosity_type visc{prm_.viscosity};
    const diffusion_type diff{prm_.diffusion};
    const turbulence_type turb(prm_.turbulence, closure_context<Real>{dx_});
    evaluate_on_every_rank<turbulence_type::enabled>(
        link_, cells_, particles_, box_, kernel_.support_radius(), step_, double(time_), overlap_,
        [&] { mark(phase_.neighbours); },
        [&](const particle_selection& s) {
          for_each_selected<launch_type>(Space::policy(), s, operators::update_pressure<view_type, Real>{particles_.view(), eos_});
        },
        [&]([[maybe_unused]] const particle_selection& s) {
          if constexpr (turbulence_type::enabled)
            for_each_selected<launch_type>(Space::policy(), s,
                              operators::sps_stress_pass<Dim, Real, view_type, kernel_type, turbulence_type, cells_view_type>{
                                  particles_.view(), cells_.view(particles_), kernel_, turb});
        },
        [&](const particle_selection& s) {
          for_each_selected<launch_type>(
              Space::policy(), s,
              operators::wcsph_rates<Dim, Real, view_type, kernel_type, viscosity_type, diffusion_type, turbulence_type,
                                      cells_view_type>{
                  particles_.view(), cells_.view(particles_), kernel_, visc, diff, turb, eos_, gravity_});
        });
    check_launch("wcsph_rates");
    mark(phase_.rates);
  }

  Real next_dt() {
    if (prm_.fixed_dt > Real(0)) return prm_.fixed_dt;
    auto lim = integrators::reduce_step_limits<Real>(Space::policy(scratch_), particles_.view(), particles_.size(),
                                                     ghost_flags());
    if (link_) {
      double m[3] = {double(lim.acc2), double(lim.speed2), double(lim.rho_max)};
      link_->max_all(m, 3);
      lim = {Real(m[0]), Real(m[1]), Real(m[2])};
    }
    const Real h = kernel_.h();
    Real dt = h / (eos_.sound_speed(std::max(lim.rho_max, eos_.prm.rho0)) + std::sqrt(lim.speed2));
    if (lim.acc2 > Real(0)) dt = std::min(dt, std::sqrt(h / std::sqrt(lim.acc2)));
    if constexpr (viscosity_type::is_laminar) dt = std::min(dt, Real(0.125) * h * h / prm_.viscosity.nu / prm_.cfl);
    return prm_.cfl * dt;
  }

  void apply_shepard() {
    rebuild();
    auto v = particles_.view();
    Real* out = thrust::raw_pointer_cast(particles_.template component<fields::density_rate>().data());
    for_each_particle(operators::shepard_density<Dim, Real, view_type, kernel_type, cells_view_type>{v, cells_.view(particles_), kernel_, out});
    for_each_particle(detail::copy_density<view_type, Real>{v, out});
    check_launch("shepard filter");
  }

  parameters prm_;
  neighbours::domain<Dim, Real> box_;
  vec<Dim, Real> gravity_;
  kernel_type kernel_;
  closures::tait<Real> eos_;
  Real dx_;
  Real time_ = Real(0);
  long step_ = 0;
  Real dt_ = Real(0);
  bool timing_ = false;
  phase_times phase_{};
  std::chrono::steady_clock::time_point last_mark_{};
  set_type particles_;
  link_type* link_ = nullptr;  // set when this simulation is one rank of a decomposed run
  overlap_buffers<typename set_type::template vector_type<std::uint32_t>> overlap_;  // only with a link
  mutable memory::scratch_pool<Space> scratch_;  // thrust temporaries of the reductions
  neighbours::cell_list<Dim, Real, typename Physics::cell_order, Space, typename Physics::neighbour_visits> cells_;
};

}  // namespace twophase_sph
