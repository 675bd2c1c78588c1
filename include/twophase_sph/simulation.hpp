/// \file simulation.hpp
/// \brief `simulation<Dim, Real, single_phase<...>, Space>`: the single-phase simulation (the
///        driver of driver/simulation_driver.hpp with driver/single_phase_model.hpp). Include
///        two_phase_simulation.hpp for two_phase physics.
#pragma once

#include "twophase_sph/driver/simulation_driver.hpp"
#include "twophase_sph/driver/single_phase_model.hpp"
