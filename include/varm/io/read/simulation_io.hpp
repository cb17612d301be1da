#pragma once
// `varm simulate`: the `simulation:` block of a scenario (its result files:
// io/write/simulation_output.hpp). Keys and defaults: docs/SIMULATION.md.

#include "varm/io/read/scenario.hpp"
#include "varm/simulation/simulation.hpp"

namespace varm::io {

/// The simulation of a scenario: its arms, goal and `simulation:` block
/// (absent: all defaults). Throws InputError naming "simulation.<key>" and the line.
Simulation read_simulation(const Scenario& scenario);

}  // namespace varm::io
