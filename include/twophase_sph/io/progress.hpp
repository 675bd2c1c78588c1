/// \file progress.hpp
/// \brief Progress lines for long runs: simulated time, steps, Δt, particle-steps per second and
///        an estimate of the wall time left, printed at most every `interval` seconds.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace twophase_sph::io {

class progress_reporter {
 public:
  /// \param particles number of particles (for particle-steps per second)
  /// \param t_end     simulated time the run goes to (s)
  /// \param interval  wall seconds between lines
  progress_reporter(long particles, double t_end, double interval = 2.0, std::FILE* out = stdout)
      : n_(particles), t_end_(t_end), interval_(interval), out_(out), start_(clock::now()), last_(start_) {}

  /// Call after every step; prints a line when `interval` wall seconds have passed (or force).
  void update(double t, long step, double dt, bool force = false) {
    const auto now = clock::now();
    if (!force && std::chrono::duration<double>(now - last_).count() < interval_) return;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double rate = wall > 0 ? double(n_) * double(step - first_step_) / wall : 0.0;
    const double frac = t_end_ > t0_ ? (t - t0_) / (t_end_ - t0_) : 1.0;
    const double left = frac > 0 ? wall * (1 - frac) / frac : 0.0;
    std::fprintf(out_,
                 "  t = %9.5f s / %g s  step %8ld  dt %.3e s  %.3e particle-steps/s  wall %7.1f s  left ~%7.1f s\n", t,
                 t_end_, step, dt, rate, wall, left);
    std::fflush(out_);
    last_ = now;
  }
  /// Marks where the run starts (a restarted run starts at its checkpoint).
  void start_at(double t0, long step0) { t0_ = t0, first_step_ = step0; }
  double wall_seconds() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

 private:
  using clock = std::chrono::steady_clock;
  long n_;
  double t_end_, interval_;
  std::FILE* out_;
  clock::time_point start_, last_;
  double t0_ = 0;
  long first_step_ = 0;
};

}  // namespace twophase_sph::io
