/// \file two_phase_simulation.hpp
/// \brief `simulation<Dim, Real, two_phase<...>, Space>`: the two-phase simulation (the driver
///        of driver/simulation_driver.hpp with driver/two_phase_model.hpp); the interface is
///        that of the single-phase one.
#pragma once

#include "twophase_sph/driver/two_phase_model.hpp"
#include "twophase_sph/physics/two_phase.hpp"
#include "twophase_sph/simulation.hpp"
