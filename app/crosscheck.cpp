// `anticipate crosscheck`: two plants of the registry side by side (by default the
// analytic plant against the Bullet plant).
#include <boost/program_options.hpp>

#include <algorithm>
#include <iomanip>
#include <iostream>

#include "app/commands.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_ref.h"
#include "sim/crosscheck.h"
#include "sim/plants.h"

namespace po = boost::program_options;

namespace anticipate::app {

int RunCrosscheck(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("seed", po::value<long long>()->default_value(1), "seed of the start states and inputs")(
      "seconds", po::value<double>()->default_value(2.0), "seconds driven per location")(
      "tolerance", po::value<double>()->default_value(0.01), "largest divergence accepted (state units)")(
      "backends", po::value<std::string>()->default_value("analytic,bullet"), "the two plants compared, A,B");
  po::variables_map vm;
  if (!ParseScene("crosscheck",
                  "Drives two plants (by default the analytic and the Bullet plant) with the same random\n"
                  "inputs, location by location, and reports the largest state divergence per location.",
                  args, options, vm))
    return 0;
  const long long seed = vm["seed"].as<long long>();
  const double seconds = vm["seconds"].as<double>(), tolerance = vm["tolerance"].as<double>();
  if (seed < 0) throw po::error("--seed must be >= 0");
  if (!(seconds > 0 && seconds <= 600)) throw po::error("--seconds must be in (0, 600]");
  if (!(tolerance > 0)) throw po::error("--tolerance must be > 0");
  const std::string backends = vm["backends"].as<std::string>();
  const auto comma = backends.find(',');
  const std::string name_a = backends.substr(0, comma);
  const std::string name_b = comma == std::string::npos ? "" : backends.substr(comma + 1);
  for (const std::string& name : {name_a, name_b})
    if (std::ranges::find(sim::PlantNames(), name) == sim::PlantNames().end())
      throw po::error("--backends must be two of " + sim::PlantNameList() + " as A,B, got '" + backends + "'");
  const auto loaded = scenes::LoadSceneRef(vm["scene"].as<std::string>());
  const scenes::Scene& scene = *loaded;
  const auto& ha = scene.automaton;
  const auto a = sim::MakePlant(name_a, ha, scene.world);
  const auto b = sim::MakePlant(name_b, ha, scene.world);
  sim::CrosscheckOptions o;
  o.seconds = seconds;
  o.time_step = scene.Config("default").td.time_step;
  bool ok = true;
  std::cout << "location  seconds  max divergence  variable\n";
  for (const auto& d : sim::Crosscheck(ha, *a, *b, static_cast<std::uint64_t>(seed), o)) {
    ok = ok && d.max_divergence <= tolerance;
    const std::ios::fmtflags flags = std::cout.flags();
    const std::streamsize precision = std::cout.precision();
    std::cout << std::left << std::setw(10) << ha.locations[d.location].name << std::right << std::setw(7)
              << std::fixed << std::setprecision(2) << d.seconds << std::setw(16) << std::scientific
              << std::setprecision(2) << d.max_divergence << "  "
              << (d.worst_variable >= 0 ? ha.variables[d.worst_variable].name : "-") << "\n";
    std::cout.flags(flags);  // the tolerance line and later output in the default format
    std::cout.precision(precision);
  }
  std::cout << (ok ? "within" : "OUTSIDE") << " tolerance " << tolerance << "\n";
  return ok ? 0 : 3;
}

}  // namespace anticipate::app
