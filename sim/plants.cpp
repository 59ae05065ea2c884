#include "sim/plants.h"

#include <stdexcept>

#include "sim/analytic_plant.h"
#include "sim/bullet_plant.h"
#include "sim/names.h"

namespace anticipate::sim {
namespace {

struct Backend {
  std::string name;
  bool needs_world;
  std::unique_ptr<Plant> (*make)(const HybridAutomaton&, const WorldSpec&);
};

// One row per backend; the first is the default of `solve`.
const std::vector<Backend>& Backends() {
  static const std::vector<Backend> backends = {
      {"bullet", true,
       [](const HybridAutomaton& ha, const WorldSpec& w) -> std::unique_ptr<Plant> {
         return std::make_unique<BulletPlant>(ha, w);
       }},
      {"analytic", false,
       [](const HybridAutomaton& ha, const WorldSpec&) -> std::unique_ptr<Plant> {
         return std::make_unique<AnalyticPlant>(ha);
       }},
  };
  return backends;
}

const Backend& Find(std::string_view name) {
  for (const Backend& b : Backends())
    if (b.name == name) return b;
  throw std::invalid_argument("unknown backend '" + std::string(name) + "'" + DidYouMean(std::string(name), PlantNames()) +
                              " (available: " + PlantNameList() + ")");
}

}  // namespace

std::unique_ptr<Plant> MakePlant(std::string_view name, const HybridAutomaton& automaton, const WorldSpec& world) {
  const Backend& backend = Find(name);
  if (backend.needs_world && !world.present)
    throw std::invalid_argument("backend '" + backend.name + "' needs a physics world, and scene '" + automaton.name +
                                "' has no world: section (--backend analytic simulates its flows alone)");
  return backend.make(automaton, world);
}

const std::vector<std::string>& PlantNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Backend& b : Backends()) out.push_back(b.name);
    return out;
  }();
  return names;
}

bool PlantNeedsWorld(std::string_view name) { return Find(name).needs_world; }

std::string PlantNameList() {
  std::string out;
  for (const std::string& name : PlantNames()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace anticipate::sim
