/// \file simulation_model.hpp
/// \brief What the simulation driver (driver/simulation_driver.hpp) asks of the model of a
///        physics: its fields and parameters, its t = 0 state, the passes of one force
///        evaluation, the integrator stages, the step limit, the density filter, the health
///        check and the observables. single_phase_model and two_phase_model are the two models;
///        `model_of<Physics>` picks one for a physics.
#pragma once

#include "twophase_sph/core/particle_selection.hpp"
#include "twophase_sph/core/rank_link.hpp"
#include "twophase_sph/core/scratch_pool.hpp"
#include "twophase_sph/neighbours/domain.hpp"
#include "twophase_sph/scenes/scene.hpp"

#include <concepts>
#include <cstdint>

namespace twophase_sph {

/// A simulation model M, with the cell list type Cells of the driver. Every pass makes its own
/// views of the set (the set may grow between passes on a rank of a decomposed run).
template <class M, class Cells>
concept simulation_model = requires(M& m, const M& cm, const scenes::scene<M::dim, typename M::real_type>& scene,
                                    const typename M::parameters& p, typename M::set_type& set, const Cells& cells,
                                    const typename M::kernel_type& kernel, const particle_selection& selection,
                                    typename M::real_type dt, memory::scratch_pool<typename M::space>& scratch,
                                    const neighbours::domain<M::dim, typename M::real_type>& box,
                                    const rank_link<typename M::set_type>* link, const std::uint8_t* skip) {
  requires std::same_as<decltype(M::dim), const int>;  // 2 or 3
  typename M::real_type;                               // float or double
  typename M::space;                                   // memory::device or memory::host
  typename M::field_types;                             // the fields of a particle
  typename M::set_type;                                // particle_set of those fields
  typename M::host_set;                                // the same on the host
  typename M::kernel_type;                             // the smoothing kernel
  typename M::viscosity_type;                          // the viscosity closure
  typename M::diffusion_type;                          // the density diffusion closure
  typename M::turbulence_type;                         // the turbulence closure
  typename M::eos_type;                                // the equation of state
  typename M::observables;                             // what observe() sums up
  typename M::parameters;  // validate(), h_over_dx, filter_period, order_ties_by_id, cells_per_support
  requires std::same_as<decltype(M::has_stress_pass), const bool>;     // a pass between pressure and rates
  requires std::same_as<decltype(M::has_density_filter), const bool>;  // density_filter() every filter_period steps
  { M::setup_name } -> std::convertible_to<const char*>;               // names the setup in a device error
  { M::rates_name } -> std::convertible_to<const char*>;               // names the evaluation in a launch error
  { M::initial_state(scene, p, true) } -> std::same_as<typename M::host_set>;  // the t = 0 particles of a scene
  M(scene, p);                                                                 // validates scene and parameters
  { cm.params() } -> std::same_as<const typename M::parameters&>;              // the parameters in use
  { cm.eos() } -> std::same_as<const typename M::eos_type&>;                   // the equation of state in use
  cm.pressure_pass(selection, set);                                            // pressure from density
  cm.stress_pass(selection, set, cells, kernel);                               // only called when has_stress_pass
  cm.rates_pass(selection, set, cells, kernel);                                // every rate of change
  cm.predict(set, dt);                                                         // integrator: first stage
  cm.correct(set, dt);                                                         // integrator: second stage
  { cm.next_dt(scratch, set, kernel, skip, link) } -> std::same_as<typename M::real_type>;  // Δt from the rates
  cm.density_filter(set, cells, kernel);                                        // only called when has_density_filter
  cm.check_health(scratch, set, box, 1L, dt, skip);                             // throws blow_up_error
  { cm.observe(scratch, set, skip) } -> std::same_as<typename M::observables>;  // sums over the fluid
};

/// The model of physics P: a specialisation gives `available = true` and
/// `template <int Dim, class Real, class Space> using type = ...`.
template <class Physics, bool TwoPhase = Physics::is_two_phase>
struct model_of {
  static constexpr bool available = false;
};

}  // namespace twophase_sph
