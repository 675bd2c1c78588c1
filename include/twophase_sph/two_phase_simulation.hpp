/// \file two_phase_simulation.hpp
/// \brief `simulation<Dim, Real, two_phase<...>, Space>`: the two-phase loop.
///        neighbours → mixture pressure → [stress pass] → rates → predictor (drag exact) →
///        neighbours → … → corrector → [mixture Shepard every N steps] → health check.
#pragma once

#include "twophase_sph/boundaries/dynamic_boundary.hpp"
#include "twophase_sph/closures/sediment/mixture_eos.hpp"
#include "twophase_sph/core/execution.hpp"
#include "twophase_sph/core/overlapped_evaluation.hpp"
#include "twophase_sph/core/particle_set.hpp"
#include "twophase_sph/integrators/two_phase_predictor_corrector.hpp"
#include "twophase_sph/neighbours/cell_list.hpp"
#include "twophase_sph/operators/mixture_shepard.hpp"
#include "twophase_sph/operators/two_phase_rates.hpp"
#include "twophase_sph/operators/two_phase_stress.hpp"
#include "twophase_sph/physics/two_phase.hpp"
#include "twophase_sph/scenes/scene.hpp"
#include "twophase_sph/simulation.hpp"
#include "twophase_sph/two_phase_diagnostics.hpp"

#include <thrust/for_each.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/transform_reduce.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace twophase_sph {

/// Run-time parameters of a two-phase simulation with physics P (defaults in brackets).
/// The grain density `rho_s` and the water density `eos.rho_f0` are the single source of these
/// constants: the simulation copies them into the drag and sediment-pressure parameters.
template <int Dim, class Real, class Physics>
struct two_phase_parameters {
  Real h_over_dx = Real(1.3);  ///< smoothing length over lattice spacing [1.3, GPUSPH]
  typename closures::mixture_tait<Real>::params eos{};
  typename Physics::template viscosity<Dim, Real>::params viscosity{};
  /// δ-SPH parameters (the term acts on the intrinsic water density ρ_f = α_fρ_f/(1 − α_s)).
  typename Physics::template density_diffusion<Dim, Real>::params diffusion{};
  typename Physics::template drag<Real>::params drag{};
  /// Sediment flux parameters (the hindrance exponent is copied from the drag).
  typename Physics::template sediment_flux<Dim, Real>::params sediment_flux{};
  typename Physics::template sediment_pressure<Real>::params sediment_pressure{};
  /// Turbulence parameters (the filter width Δ is set to the scene's dx).
  typename Physics::template turbulence<Dim, Real>::params turbulence{};
  Real rho_s = Real(2650);        ///< grain density (kg/m³) [natural sand]
  Real alpha_floor = Real(1e-6);  ///< α_s floor inside logarithms [SedFoam's alphaSmall]
  vec<Dim, Real> body_force = vec<Dim, Real>::Zero();  ///< added to gravity, both phases (per unit mass)
  Real cfl = Real(0.2);     ///< Courant factor of the adaptive step [0.2]
  Real fixed_dt = Real(0);  ///< > 0: use this Δt instead of the adaptive one
  int filter_period = 10;   ///< steps between mixture Shepard filters (if the physics has one) [10]
  /// Bit d set: velocities along axis d are held at zero (both phases). For idealised tests only:
  /// the 1-D settling column holds x (bit 0), because a dense suspension over clear water is
  /// Rayleigh–Taylor unstable in 2-D, an instability the 1-D analytical solution excludes. [0]
  unsigned held_axes = 0;
  /// Sort the particles of each cell by id, so that a decomposed run equals the single-process
  /// run bit for bit (see simulation_parameters::order_ties_by_id) [false]
  bool order_ties_by_id = false;
  /// Cells per support radius of the neighbour search (neighbours::cell_grid): 1 or 2. With 2 the
  /// search tests about 1.8× (3D) fewer candidates and holds 2^Dim times more cell ranges; results
  /// agree with 1 to round-off (sums within a cell run in another order) [1]
  int cells_per_support = 1;
  /// Take the clear-water hydrostatic pressure p_h = ρ_f0 |g| max(z_s − z, 0) (z_s = the scene's
  /// surface_level) out of the pressure pair sums and apply its gradient exactly (both phases).
  /// Needed where a small density difference must drive the flow — dilute suspensions, turbidity
  /// and lock-exchange currents: without it the particle lattice, stiffened by the hydrostatic
  /// pressure, holds a baroclinic stress of a few % of ρ_f0 g H at rest (operators/two_phase_rates.hpp,
  /// "Hydrostatic reference"). For flows whose free surface stays near surface_level (tanks,
  /// columns); not for dam breaks, whose dry bed below surface_level would feel p_h's support.
  /// Needs gravity along −z (axis Dim − 1) only. [false]
  bool hydrostatic_reference = false;

  void validate() const {
    auto bad = [](const std::string& what) { throw std::invalid_argument("twophase_sph: parameter " + what); };
    if (!(h_over_dx >= Real(1) && h_over_dx <= Real(3))) bad("h_over_dx must be in [1, 3]");
    if (!(eos.rho_f0 > Real(0))) bad("eos.rho_f0 must be positive");
    if (!(eos.c0 > Real(0))) bad("eos.c0 (sound speed) must be positive");
    if (!(eos.xi >= Real(1))) bad("eos.xi must be >= 1");
    if (!(rho_s > Real(0))) bad("rho_s (grain density) must be positive");
    if (!(alpha_floor > Real(0) && alpha_floor < Real(0.01))) bad("alpha_floor must be in (0, 0.01)");
    if (!(cfl > Real(0) && cfl <= Real(1))) bad("cfl must be in (0, 1]");
    if (!(fixed_dt >= Real(0))) bad("fixed_dt must be >= 0 (0 = adaptive)");
    if (filter_period < 1) bad("filter_period must be >= 1");
    if (cells_per_support < 1 || cells_per_support > 2) bad("cells_per_support must be 1 or 2");
    if (held_axes >= (1u << Dim) - 1u) bad("held_axes may hold at most Dim - 1 axes (bits below Dim)");
  }
};

namespace detail {
template <class Real>
struct two_phase_step_limits {
  Real acc2 = Real(0), speed2 = Real(0), c_max = Real(0), nu_max = Real(0);
};
template <class Real>
struct combine_two_phase_step_limits {
  TWOPHASE_SPH_HOST_DEVICE two_phase_step_limits<Real> operator()(const two_phase_step_limits<Real>& a,
                                                                  const two_phase_step_limits<Real>& b) const {
    return {a.acc2 > b.acc2 ? a.acc2 : b.acc2, a.speed2 > b.speed2 ? a.speed2 : b.speed2,
            a.c_max > b.c_max ? a.c_max : b.c_max, a.nu_max > b.nu_max ? a.nu_max : b.nu_max};
  }
};
/// Largest non-drag acceleration, speed (either phase), sound speed and stress-pass viscosity.
template <class View, class Real, bool HasStress>
struct particle_two_phase_step_limits {
  View v;
  closures::mixture_tait<Real> eos;
  const std::uint8_t* skip = nullptr;
  TWOPHASE_SPH_HOST_DEVICE two_phase_step_limits<Real> operator()(int i) const {
    if (skip != nullptr && skip[i] != 0) return {};
    if (load<fields::kind>(v, i) != std::uint8_t(fields::particle_kind::fluid)) return {};
    constexpr int Dim = View::dim;
    const Real af = norm2<Dim, Real>(load<fields::acceleration>(v, i));
    const Real as = norm2<Dim, Real>(load<fields::sediment_acceleration>(v, i));
    const Real uf = norm2<Dim, Real>(load<fields::velocity>(v, i));
    const Real us = norm2<Dim, Real>(load<fields::sediment_velocity>(v, i));
    Real nu = Real(0);
    if constexpr (HasStress) nu = load<fields::max_viscosity>(v, i);
    return {af > as ? af : as, uf > us ? uf : us,
            eos.sound_speed(load<fields::density>(v, i), load<fields::sediment_fraction>(v, i)), nu};
  }
};
}  // namespace detail

/// The two-phase simulation (see the file comment; the interface is that of the single-phase one).
template <int Dim, class Real, class Physics, class Space>
class simulation<Dim, Real, Physics, Space, true> {
 public:
  using field_types = typename Physics::field_types;
  using set_type = particle_set<Dim, Real, field_types, Space>;
  using host_set = particle_set<Dim, Real, field_types, memory::host>;
  using kernel_type = typename Physics::template kernel<Dim, Real>;
  using viscosity_type = typename Physics::template viscosity<Dim, Real>;
  using diffusion_type = typename Physics::template density_diffusion<Dim, Real>;
  using drag_type = typename Physics::template drag<Real>;
  using flux_type = typename Physics::template sediment_flux<Dim, Real>;
  using pressure_type = typename Physics::template sediment_pressure<Real>;
  using turbulence_type = typename Physics::template turbulence<Dim, Real>;
  using parameters = two_phase_parameters<Dim, Real, Physics>;
  static constexpr bool has_stress_pass = Physics::has_stress_pass;

  simulation(const scenes::scene<Dim, Real>& s, const parameters& p)
      : simulation(initial_state(s, p), s, p, Real(0), 0, Real(0)) {}

  /// The particles of scene `s` at t = 0 as this simulation sets them up (mixture EOS density
  /// from the hydrostatic or the scene's pressure, id = index in the scene), on the host.
  /// \param part_of_scene true when `s` is a part of a scene validated as a whole (a rank's
  ///        slab, which may hold no fluid): only the parameters are validated then.
  static host_set initial_state(const scenes::scene<Dim, Real>& s, const parameters& p, bool part_of_scene = false) {
    const parameters prm = synced(s, p, !part_of_scene);
    const closures::mixture_tait<Real> eos(prm.eos);
    const int n = s.size();
    host_set host(n);
    const Real g = std::sqrt(norm2<Dim, Real>(s.gravity));
    const double cell = std::pow(double(s.dx), Dim);
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < Dim; ++d) {
        host.template component<fields::position>(d)[i] = s.position[i][d];
        host.template component<fields::velocity>(d)[i] = s.velocity[i][d];
        host.template component<fields::sediment_velocity>(d)[i] = s.velocity[i][d];
      }
      const bool wall = s.kind[i] != std::uint8_t(fields::particle_kind::fluid);
      const double alpha = s.sediment_fraction.empty() ? 0.0 : double(s.sediment_fraction[i]);
      const double depth = std::max(0.0, double(s.surface_level) - double(s.position[i][Dim - 1]));
      const double p0 = s.pressure.empty() ? double(prm.eos.rho_f0) * g * depth : double(s.pressure[i]);
      double q = eos.water_partial_density(p0, alpha);
      if (wall) q = std::max(q, double(prm.eos.rho_f0));
      const Real mass = Real(q * cell);
      host.template component<fields::density>()[i] = Real(q);
      host.template component<fields::mass>()[i] = mass;
      host.template component<fields::sediment_volume>()[i] = Real(alpha * cell);
      host.template component<fields::sediment_fraction>()[i] = Real(alpha * cell) * Real(q) / mass;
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
      : prm_(synced(s, p)), box_(s.box), gravity_(s.gravity + p.body_force), kernel_(p.h_over_dx * s.dx),
        eos_(p.eos), dx_(s.dx), time_(time), step_(step), dt_(last_dt) {
    if (prm_.hydrostatic_reference) {
      hydrostatic_level_ = s.surface_level;
      hydrostatic_gradient_ = -prm_.eos.rho_f0 * s.gravity[Dim - 1];
    }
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
    if (timing_) {
      synchronize();
      last_mark_ = std::chrono::steady_clock::now();
    }
    evaluate_rates();
    mark(phase_.dt);
    const Real dt = next_dt();
    const drag_type drag{prm_.drag};
    auto v = particles_.view();
    for_each_particle(integrators::two_phase_predict<view_type, Real, drag_type>{v, dt, drag, prm_.rho_s, prm_.held_axes});
    for_each_particle(boundaries::wall_density_floor<view_type, Real>{v, prm_.eos.rho_f0});
    mark(phase_.integrate);
    evaluate_rates();
    v = particles_.view();
    for_each_particle(integrators::two_phase_correct<view_type, Real, drag_type>{v, dt, drag, prm_.rho_s, prm_.held_axes});
    for_each_particle(boundaries::wall_density_floor<view_type, Real>{v, prm_.eos.rho_f0});
    mark(phase_.integrate);
    ++step_;
    time_ += dt;
    dt_ = dt;
    if constexpr (Physics::density_filter::enabled) {
      if (step_ % prm_.filter_period == 0) apply_shepard();
      mark(phase_.filter);
    }
    check_on_every_rank(link_, step_, double(time_), [&] {
      check_two_phase_health(Space::policy(scratch_), particles_, box_, step_, time_, Real(0.5) * prm_.eos.rho_f0,
                             Real(2) * prm_.eos.rho_f0, prm_.eos.c0, ghost_flags());
    });
    mark(phase_.health);
  }

  struct phase_times {
    double neighbours = 0, rates = 0, dt = 0, integrate = 0, filter = 0, health = 0;
    double total() const { return neighbours + rates + dt + integrate + filter + health; }
  };
  /// Wall seconds per phase (synchronises the device at each phase boundary while on).
  void enable_phase_timing(bool on) {
    timing_ = on;
    phase_ = {};
    if (on) {
      synchronize();
      last_mark_ = std::chrono::steady_clock::now();
    }
  }
  const phase_times& phases() const { return phase_; }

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
  const closures::mixture_tait<Real>& eos() const { return eos_; }
  const parameters& params() const { return prm_; }
  const neighbours::domain<Dim, Real>& domain() const { return box_; }
  const set_type& particles() const { return particles_; }
  set_type& particles() { return particles_; }
  host_set host_copy() const { return host_set(particles_); }
  /// Water mass, sediment volume Σ V_s, volume, energy, extremes (double sums).
  two_phase_observables observe() const {
    auto v = const_cast<set_type&>(particles_).view();
    return reduce_two_phase_observables<Real>(Space::policy(scratch_), v, particles_.size(), prm_.rho_s,
                                              ghost_flags());
  }
  std::size_t memory_bytes() const { return particles_.memory_bytes() + cells_.memory_bytes(); }

 private:
  using view_type = typename set_type::view_type;

  static parameters synced(const scenes::scene<Dim, Real>& s, const parameters& p, bool check_scene = true) {
    if (check_scene) s.validate();
    p.validate();
    if (p.hydrostatic_reference) {
      bool vertical = s.gravity[Dim - 1] < Real(0);
      for (int d = 0; d + 1 < Dim; ++d) vertical = vertical && s.gravity[d] == Real(0);
      if (!vertical)
        throw std::invalid_argument("twophase_sph: parameter hydrostatic_reference needs the scene's gravity along -z "
                                    "only (put other forces in body_force)");
    }
    parameters q = p;
    q.drag.rho_s = p.rho_s;
    q.drag.rho_f = p.eos.rho_f0;
    q.drag.g = std::sqrt(norm2<Dim, Real>(s.gravity));
    q.sediment_flux.n = p.drag.n;
    if constexpr (requires { q.sediment_pressure.rho_s; }) q.sediment_pressure.rho_s = p.rho_s;
    if constexpr (requires { q.turbulence.delta; }) q.turbulence.delta = s.dx;
    drag_type{q.drag}.validate();
    return q;
  }

  template <class F>
  void for_each_particle(const F& f) {
    for_each_selected(Space::policy(), particle_selection::range(0, particles_.size()), f);
  }

  void prepare() {
    rebuild();
    for_each_particle(operators::update_mixture_pressure<view_type, Real>{particles_.view(), eos_});
    check_device("two-phase simulation setup");
  }

  void rebuild() {
    build_cells_on_every_rank(link_, cells_, particles_, box_, kernel_.support_radius(), step_, double(time_));
  }

  void mark(double& slot) {
    if (!timing_) return;
    synchronize();
    const auto now = std::chrono::steady_clock::now();
    slot += std::chrono::duration<double>(now - last_mark_).count();
    last_mark_ = now;
  }

  /// Neighbour build, mixture pressure, stress pass (when a closure needs it) and rates of every
  /// particle (core/overlapped_evaluation.hpp: the same sums, overlapped with the halo exchange
  /// on a rank of a decomposed run).
  void evaluate_rates() {
    const turbulence_type turb{prm_.turbulence};
    evaluate_on_every_rank<has_stress_pass>(
        link_, cells_, particles_, box_, kernel_.support_radius(), step_, double(time_), overlap_,
        [&] { mark(phase_.neighbours); },
        [&](const particle_selection& s) {
          for_each_selected(Space::policy(), s,
                            operators::update_mixture_pressure<view_type, Real>{particles_.view(), eos_});
        },
        [&]([[maybe_unused]] const particle_selection& s) {
          if constexpr (has_stress_pass)
            for_each_selected(
                Space::policy(), s,
                operators::two_phase_stress_pass<Dim, Real, view_type, kernel_type, pressure_type, turbulence_type>{
                    particles_.view(), cells_.view(particles_), kernel_, pressure_type{prm_.sediment_pressure}, turb,
                    prm_.rho_s});
        },
        [&](const particle_selection& s) {
          for_each_selected(Space::policy(), s,
                            operators::two_phase_rates<Dim, Real, view_type, kernel_type, viscosity_type, diffusion_type,
                                                       flux_type, drag_type, turbulence_type, has_stress_pass>{
                                particles_.view(), cells_.view(particles_), kernel_, viscosity_type{prm_.viscosity},
                                diffusion_type{prm_.diffusion}, flux_type{prm_.sediment_flux}, drag_type{prm_.drag},
                                turb, eos_, operators::two_phase_constants<Dim, Real>{gravity_, prm_.rho_s, prm_.alpha_floor,
                                                                                          hydrostatic_level_, hydrostatic_gradient_}});
        });
    check_launch("two_phase_rates");
    mark(phase_.rates);
  }

  Real next_dt() {
    if (prm_.fixed_dt > Real(0)) return prm_.fixed_dt;
    auto lim = thrust::transform_reduce(
        Space::policy(scratch_), thrust::counting_iterator<int>(0), thrust::counting_iterator<int>(particles_.size()),
        detail::particle_two_phase_step_limits<view_type, Real, has_stress_pass>{particles_.view(), eos_, ghost_flags()},
        detail::two_phase_step_limits<Real>{}, detail::combine_two_phase_step_limits<Real>{});
    if (link_) {
      double m[4] = {double(lim.acc2), double(lim.speed2), double(lim.c_max), double(lim.nu_max)};
      link_->max_all(m, 4);
      lim = {Real(m[0]), Real(m[1]), Real(m[2]), Real(m[3])};
    }
    const Real h = kernel_.h();
    Real dt = h / (std::max(lim.c_max, prm_.eos.c0) + std::sqrt(lim.speed2));
    if (lim.acc2 > Real(0)) dt = std::min(dt, std::sqrt(h / std::sqrt(lim.acc2)));
    Real nu = lim.nu_max;
    if constexpr (viscosity_type::is_laminar) nu = std::max(nu, prm_.viscosity.nu);
    if (nu > Real(0)) dt = std::min(dt, Real(0.125) * h * h / nu / prm_.cfl);
    return prm_.cfl * dt;
  }

  void apply_shepard() {
    rebuild();
    auto v = particles_.view();
    Real* scratch = thrust::raw_pointer_cast(particles_.template component<fields::density_rate>().data());
    for_each_particle(operators::mixture_shepard_density<Dim, Real, view_type, kernel_type>{v, cells_.view(particles_), kernel_, scratch});
    for_each_particle(operators::apply_mixture_shepard<view_type, Real>{v, scratch});
    check_launch("mixture shepard filter");
  }

  parameters prm_;
  neighbours::domain<Dim, Real> box_;
  vec<Dim, Real> gravity_;
  Real hydrostatic_level_ = Real(0), hydrostatic_gradient_ = Real(0);  ///< p_h of hydrostatic_reference (0: off)
  kernel_type kernel_;
  closures::mixture_tait<Real> eos_;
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
  neighbours::cell_list<Dim, Real, typename Physics::cell_order, Space> cells_;
};

}  // namespace twophase_sph
