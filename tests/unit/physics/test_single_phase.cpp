// Tests of physics/single_phase.hpp: options pick the named policies in any order, defaults are
// the documented ones, and a policy that is not selected adds no stored field (its memory cost
// is zero; its time cost is zero because the passes test it with if constexpr).
#include "catch_compat.hpp"

#include <twophase_sph/core/particle_set.hpp>
#include <twophase_sph/physics/single_phase.hpp>

#include <type_traits>

namespace test_single_phase {  // a test group compiles its sources as one unit

namespace tps = twophase_sph;
namespace c = twophase_sph::closures;

TEST_CASE("single_phase defaults and named options", "[physics][options]") {
  using d = tps::single_phase<>;
  STATIC_REQUIRE(std::is_same_v<d::viscosity<2, float>, c::artificial_monaghan<2, float>>);
  STATIC_REQUIRE(std::is_same_v<d::density_diffusion<3, double>, c::delta_sph_fourtakas<3, double>>);
  STATIC_REQUIRE(std::is_same_v<d::turbulence<3, float>, c::no_turbulence<3, float>>);
  STATIC_REQUIRE(std::is_same_v<d::integrator, tps::integrators::predictor_corrector>);
  STATIC_REQUIRE(std::is_same_v<d::density_filter, tps::filters::none>);
  using p = tps::single_phase<tps::integrator<tps::integrators::symplectic>, tps::turbulence<c::smagorinsky_sps>,
                              tps::viscosity<c::laminar_morris>, tps::density_filter<tps::filters::shepard>,
                              tps::density_diffusion<c::delta_sph_molteni>>;
  STATIC_REQUIRE(std::is_same_v<p::viscosity<2, float>, c::laminar_morris<2, float>>);
  STATIC_REQUIRE(std::is_same_v<p::density_diffusion<2, float>, c::delta_sph_molteni<2, float>>);
  STATIC_REQUIRE(std::is_same_v<p::turbulence<2, float>, c::smagorinsky_sps<2, float>>);
  STATIC_REQUIRE(std::is_same_v<p::integrator, tps::integrators::symplectic>);
  STATIC_REQUIRE(std::is_same_v<p::density_filter, tps::filters::shepard>);
}

TEST_CASE("unselected policies store nothing", "[physics][memory]") {
  using base = tps::single_phase<>;
  using sps = tps::single_phase<tps::turbulence<c::smagorinsky_sps>>;
  using laminar = tps::single_phase<tps::viscosity<c::laminar_morris>>;
  using filtered =
      tps::single_phase<tps::density_filter<tps::filters::shepard>, tps::density_diffusion<c::no_density_diffusion>>;
  using set_base = tps::particle_set<3, float, base::field_types>;
  // 3D float: x, u, x0, u0, a (5 × 12) + ρ, p, m, ρ0, dρ/dt (5 × 4) + kind (1) + id (4) = 85 bytes
  STATIC_REQUIRE(set_base::field_bytes_per_particle() == 85);
  // SPS adds its symmetric stress (6 floats in 3D), no-slip laminar viscosity the wall normal and distance
  STATIC_REQUIRE(tps::particle_set<3, float, sps::field_types>::field_bytes_per_particle() == 85 + 24);
  STATIC_REQUIRE(tps::particle_set<3, float, laminar::field_types>::field_bytes_per_particle() == 85 + 16);
  // a filter and no diffusion need no storage at all
  STATIC_REQUIRE(tps::particle_set<3, float, filtered::field_types>::field_bytes_per_particle() == 85);
  STATIC_REQUIRE_FALSE(tps::has_field_v<tps::fields::sps_stress, base::field_types>);
  STATIC_REQUIRE_FALSE(tps::has_field_v<tps::fields::wall_normal, base::field_types>);
}

}  // namespace test_single_phase
