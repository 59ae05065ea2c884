#pragma once
// The registry of plants: the one place that knows every backend by name. The app,
// the benchmarks, the crosscheck and the contract tests build plants only through
// it, so a new backend is one row in sim/plants.cpp (and its own files).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/hybrid_automaton.h"
#include "sim/plant.h"
#include "sim/world.h"

namespace anticipate::sim {

// A fresh plant of backend `name`, in the task's initial location and state. The plant
// keeps references to `automaton` and `world`, which must outlive it. Throws
// std::invalid_argument for an unknown name ("unknown backend 'x' (available: bullet,
// analytic)") and for a backend that needs a world when `world.present` is false
// ("... has no world: section").
std::unique_ptr<Plant> MakePlant(std::string_view name, const HybridAutomaton& automaton, const WorldSpec& world);

// Every registered backend, the default ("bullet") first.
const std::vector<std::string>& PlantNames();

// Whether backend `name` needs the scene's world: section (a physics backend). Throws
// std::invalid_argument for an unknown name, as MakePlant does.
bool PlantNeedsWorld(std::string_view name);

// "bullet, analytic": the names for messages.
std::string PlantNameList();

}  // namespace anticipate::sim
