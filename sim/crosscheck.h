#pragma once
// Drives two plants with the same input sequence, location by location, and reports
// how far their states drift apart: typically the analytic model against the physics.
// Any two plants will do; `anticipate crosscheck --backends A,B` picks them by name
// from the registry (sim/plants.h), which this file does not depend on.
#include <string>
#include <vector>

#include "sim/hybrid_automaton.h"
#include "sim/plant.h"

namespace anticipate::sim {

struct CrosscheckOptions {
  double seconds = 2.0;        // s per location
  double time_step = 0.01;     // s per input sample
  double hold = 0.25;          // s an input value is held
  double input_fraction = 0.5; // inputs uniform in +- this fraction of their limits
};

struct LocationDivergence {
  int location = -1;
  double max_divergence = 0;   // largest |x_a - x_b|_inf, state units
  int worst_variable = -1;
  double seconds = 0;          // s driven (less than asked where a plant came within 2% of an invariant face)
};

// Each location starts, on both plants, from a seeded uniform state of its invariant
// set shrunk to 60% about its centre (the box and each constraint's slab).
std::vector<LocationDivergence> Crosscheck(const HybridAutomaton& automaton, Plant& a, Plant& b, std::uint64_t seed,
                                           const CrosscheckOptions& options = {});

}  // namespace anticipate::sim
