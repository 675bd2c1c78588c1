/// \file simulation_io.hpp
/// \brief Snapshots (HDF5 + XDMF for ParaView) and checkpoints of a twophase_sph::simulation.
///        Host only; needs HDF5 (link `twophase_sph_hdf5`): without it this header declares nothing.
///
/// - `write_snapshot(series, sim)`: position, velocity, pressure, density, kind, id, each with its
///   `units` attribute (m, m/s, Pa, kg/m^3, 1) (and any
///   stored SPS stress is left out: snapshots hold what a user plots); two-phase simulations add
///   sediment fraction and velocity, water partial and intrinsic density, sediment pressure.
/// - `save_checkpoint(path, sim, configuration)` stores every field bit for bit with time, step
///   and the last Δt; `load_checkpoint<Sim>(path, configuration)` returns them for the restart
///   constructor of the simulation, and refuses a checkpoint written for another configuration.
#pragma once

#include "twophase_sph/io/checkpoint.hpp"
#include "twophase_sph/io/snapshot_writer.hpp"

#if __has_include(<hdf5.h>)

#include "twophase_sph/core/fields.hpp"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace twophase_sph::io {

/// Writes one snapshot of `sim` (any simulation<Dim, Real, Physics, Space>) into `series`.
template <class Sim>
std::filesystem::path write_snapshot(snapshot_series& series, const Sim& sim) {
  const auto h = sim.host_copy();
  constexpr int Dim = Sim::host_set::dim;
  using Real = typename Sim::host_set::real_type;
  const std::size_t n = std::size_t(h.size());
  auto interleave = [&](auto tag) {
    using Tag = decltype(tag);
    std::vector<Real> out(n * Dim);
    for (int d = 0; d < Dim; ++d) {
      const auto& c = h.template component<Tag>(d);
      for (std::size_t i = 0; i < n; ++i) out[i * Dim + d] = c[i];
    }
    return out;
  };
  auto scalar = [&](auto tag) {
    using Tag = decltype(tag);
    const auto& c = h.template component<Tag>();
    return std::vector<component_t<Tag, Dim, Real>>(c.begin(), c.end());
  };
  const auto x = interleave(fields::position{}), u = interleave(fields::velocity{});
  const auto p = scalar(fields::pressure{}), rho = scalar(fields::density{});
  const auto kind = scalar(fields::kind{});
  const auto id = scalar(fields::id{});
  using fields_t = typename Sim::field_types;
  if constexpr (has_field_v<fields::sediment_fraction, fields_t>) {
    // two-phase: α_s, u_s, the intrinsic water density ρ_f = α_fρ_f/(1 − α_s), and p_s if stored
    const auto alpha = scalar(fields::sediment_fraction{}), us = interleave(fields::sediment_velocity{});
    std::vector<Real> rho_f(n);
    for (std::size_t i = 0; i < n; ++i) rho_f[i] = rho[i] / (Real(1) - alpha[i]);
    std::vector<snapshot_field> out = {snapshot_field::vector("velocity", u, Dim, "m/s"),
                                       snapshot_field::vector("sediment_velocity", us, Dim, "m/s"),
                                       snapshot_field::scalar("sediment_fraction", alpha, "1"),
                                       snapshot_field::scalar("pressure", p, "Pa"),
                                       snapshot_field::scalar("water_partial_density", rho, "kg/m^3"),
                                       snapshot_field::scalar("water_density", rho_f, "kg/m^3"),
                                       snapshot_field::scalar("kind", kind, "1"),
                                       snapshot_field::scalar("id", id, "1")};
    std::vector<Real> ps;
    if constexpr (has_field_v<fields::sediment_pressure, fields_t>) {
      ps = scalar(fields::sediment_pressure{});
      out.push_back(snapshot_field::scalar("sediment_pressure", ps, "Pa"));
    }
    return series.write(double(sim.time()), sim.step_count(), n, Dim, std::span<const Real>(x), out);
  } else {
    return series.write(double(sim.time()), sim.step_count(), n, Dim, std::span<const Real>(x),
                        {snapshot_field::vector("velocity", u, Dim, "m/s"), snapshot_field::scalar("pressure", p, "Pa"),
                         snapshot_field::scalar("density", rho, "kg/m^3"), snapshot_field::scalar("kind", kind, "1"),
                         snapshot_field::scalar("id", id, "1")});
  }
}

namespace detail {
template <class Tag, class Set, class Data>
void put_field(const Set& h, Data& data) {
  constexpr int Dim = Set::dim;
  using T = component_t<Tag, Dim, typename Set::real_type>;
  for (int c = 0; c < extent_v<Tag, Dim>; ++c) {
    const auto& src = h.template component<Tag>(c);
    std::vector<T> v(src.begin(), src.end());
    const std::string key = std::string(Tag::label) + "." + std::to_string(c);
    if constexpr (std::is_same_v<T, double>) data.f64[key] = std::move(v);
    else if constexpr (std::is_same_v<T, float>) data.f32[key] = std::move(v);
    else if constexpr (std::is_same_v<T, std::uint32_t>) data.u32[key] = std::move(v);
    else data.u8[key] = std::move(v);
  }
}
template <class Tag, class Set, class Data>
void get_field(Set& h, const Data& data, const std::filesystem::path& path) {
  constexpr int Dim = Set::dim;
  using T = component_t<Tag, Dim, typename Set::real_type>;
  for (int c = 0; c < extent_v<Tag, Dim>; ++c) {
    const std::string key = std::string(Tag::label) + "." + std::to_string(c);
    const std::vector<T>* v = nullptr;
    if constexpr (std::is_same_v<T, double>) v = data.f64.count(key) ? &data.f64.at(key) : nullptr;
    else if constexpr (std::is_same_v<T, float>) v = data.f32.count(key) ? &data.f32.at(key) : nullptr;
    else if constexpr (std::is_same_v<T, std::uint32_t>) v = data.u32.count(key) ? &data.u32.at(key) : nullptr;
    else v = data.u8.count(key) ? &data.u8.at(key) : nullptr;
    if (!v || v->size() != std::size_t(h.size()))
      throw std::runtime_error("checkpoint " + path.string() + ": field '" + key +
                               "' is missing or has the wrong length");
    auto& dst = h.template component<Tag>(c);
    for (std::size_t i = 0; i < v->size(); ++i) dst[i] = (*v)[i];
  }
}
template <class Set, class... Tags>
void put_all(const Set& h, checkpoint_data& data, field_list<Tags...>) {
  (put_field<Tags>(h, data), ...);
}
template <class Set, class... Tags>
void get_all(Set& h, const checkpoint_data& data, const std::filesystem::path& path, field_list<Tags...>) {
  (get_field<Tags>(h, data, path), ...);
}
}  // namespace detail

/// Saves every field of `sim` with its time, step and last Δt. `configuration` names the
/// physics and precision (e.g. "single_phase<>/2D/float") and is checked on load.
template <class Sim>
void save_checkpoint(const std::filesystem::path& path, const Sim& sim, const std::string& configuration) {
  checkpoint_data data;
  data.time = double(sim.time());
  data.step = sim.step_count();
  data.dt = double(sim.last_dt());
  data.configuration = configuration;
  const auto h = sim.host_copy();
  detail::put_all(h, data, typename Sim::field_types{});
  data.u32["particle_count"] = {std::uint32_t(h.size())};
  write_checkpoint(path, data);
}

/// A loaded checkpoint: the particles and the clock.
template <class Sim>
struct loaded_checkpoint {
  typename Sim::host_set particles;
  double time = 0;
  long step = 0;
  double dt = 0;
};

/// Reads a checkpoint written by save_checkpoint for the same configuration.
template <class Sim>
loaded_checkpoint<Sim> load_checkpoint(const std::filesystem::path& path, const std::string& configuration) {
  const checkpoint_data data = read_checkpoint(path);
  if (data.configuration != configuration)
    throw std::runtime_error("checkpoint " + path.string() + " was written for '" + data.configuration +
                             "', this run is '" + configuration + "'");
  const auto it = data.u32.find("particle_count");
  if (it == data.u32.end() || it->second.size() != 1)
    throw std::runtime_error("checkpoint " + path.string() + " has no particle_count");
  loaded_checkpoint<Sim> out;
  out.particles.resize(int(it->second[0]));
  detail::get_all(out.particles, data, path, typename Sim::field_types{});
  out.time = data.time;
  out.step = long(data.step);
  out.dt = data.dt;
  return out;
}

}  // namespace twophase_sph::io

#endif
