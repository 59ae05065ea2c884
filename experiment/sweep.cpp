#include "experiment/sweep.h"

#include <algorithm>
#include <charconv>
#include <iomanip>
#include <sstream>

#include "learning/learner_config.h"
#include "scenes/families.h"
#include "sim/names.h"
#include "sim/plants.h"

namespace anticipate::experiment {

namespace {

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The text that reads back to exactly `v`.
std::string Shortest(double v) {
  std::ostringstream o;
  o << std::setprecision(17) << v;
  return o.str();
}

void RequireEach(const std::vector<int>& values, int lo, int hi, const char* what) {
  for (int v : values)
    if (v < lo || v > hi)
      throw SweepError(std::string(what) + ": " + std::to_string(v) + " is not in " + std::to_string(lo) + ".." +
                       std::to_string(hi));
}

std::vector<RunSpec> Seeds(RunSpec base, int seeds) {
  std::vector<RunSpec> specs;
  for (int s = 1; s <= seeds; ++s) {
    base.seed = static_cast<std::uint64_t>(s);
    specs.push_back(base);
  }
  return specs;
}

}  // namespace

std::vector<std::string> SplitList(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<std::string> FamilyInstances(const std::string& family, const std::string& split, int instances) {
  if (instances < 1 || instances > 100000) throw SweepError("instances must be in 1..100000");
  try {  // NAME or NAME(option=value,...), as in an instance reference
    scenes::ParseFamilyRef(family + ":" + split + ":0");
  } catch (const std::invalid_argument& e) {
    throw SweepError(e.what());
  }
  std::vector<std::string> refs;
  for (int k = 0; k < instances; ++k) refs.push_back(family + ":" + split + ":" + std::to_string(k));
  return refs;
}

std::vector<std::pair<Overrides, std::string>> GridCombinations(const std::vector<std::pair<std::string, std::string>>& grid) {
  std::vector<std::pair<Overrides, std::string>> combos = {{{}, ""}};
  for (const auto& [name, list] : grid) {
    const auto values = SplitList(list);
    if (values.empty()) throw SweepError("--grid " + name + "=: no values");
    std::vector<std::pair<Overrides, std::string>> next;
    for (const auto& [overrides, label] : combos)
      for (const auto& v : values) {
        auto o = overrides;
        o.emplace_back(name, v);
        next.emplace_back(o, label + (label.empty() ? "" : ",") + name + "=" + v);
      }
    combos = std::move(next);
  }
  return combos;
}

// Both switches set in every mode, so that a configuration's own values (paper: no
// model prior) do not decide the mode.
std::vector<std::pair<Overrides, std::string>> WithAblation(const std::vector<std::pair<Overrides, std::string>>& grid,
                                                            const std::vector<std::string>& wanted) {
  std::vector<std::string> ids;
  for (const AblationMode& m : AblationModes()) ids.push_back(m.id);
  for (const auto& w : wanted)
    if (std::ranges::find(ids, w) == ids.end())
      throw SweepError("--ablation: unknown mode '" + w + "'" + sim::DidYouMean(w, ids) + " (" + Join(ids) + ")");
  std::vector<const AblationMode*> modes;
  for (const AblationMode& m : AblationModes())
    if (std::ranges::find(wanted, m.id) != wanted.end()) modes.push_back(&m);
  if (modes.size() < 2) throw SweepError("--ablation needs at least two modes of " + Join(ids));
  std::vector<std::pair<Overrides, std::string>> out;
  for (const auto& [overrides, label] : grid)
    for (const AblationMode* m : modes) {
      auto o = overrides;
      o.emplace_back("value.model_prior.enabled", m->model_prior);
      o.emplace_back("trainer.td_learning", m->td_learning);
      o.emplace_back("trainer.model_refit", m->model_refit);
      out.emplace_back(o, label + (label.empty() ? "" : ",") + kAblationLabelPrefix + m->id);
    }
  return out;
}

std::pair<int, int> ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  int i = -1, n = -1;
  if (slash != std::string::npos) {
    const char* begin = text.data();
    const auto [end_i, error_i] = std::from_chars(begin, begin + slash, i);
    const auto [end_n, error_n] = std::from_chars(begin + slash + 1, begin + text.size(), n);
    if (error_i != std::errc() || end_i != begin + slash || error_n != std::errc() || end_n != begin + text.size())
      i = n = -1;
  }
  if (i < 0 || n < 1 || i >= n || n > 100000)
    throw SweepError("--shard '" + text + "': expected I/N with 0 <= I < N <= 100000 (e.g. 0/4)");
  return {i, n};
}

std::vector<SweepGroup> ExpandSweep(const SweepSpec& spec, SceneCache& cache, const std::function<void()>& before_load) {
  if (spec.seeds < 1 || spec.seeds > 10000) throw SweepError("--seeds must be in 1..10000");
  if (spec.threads < 1 || spec.threads > 256) throw SweepError("--threads must be in 1..256");
  for (const auto& b : spec.backends)
    if (std::ranges::find(sim::PlantNames(), b) == sim::PlantNames().end())
      throw SweepError("--backends: unknown backend '" + b + "'" + sim::DidYouMean(b, sim::PlantNames()) +
                       " (available: " + sim::PlantNameList() + ")");
  for (const auto& p : spec.planners)
    if (std::ranges::find(learning::PlannerNames(), p) == learning::PlannerNames().end())
      throw SweepError("--planners: unknown planner '" + p + "'" + sim::DidYouMean(p, learning::PlannerNames()));
  RequireEach(spec.rbf_centres, 2, 64, "--rbf-centres");
  RequireEach(spec.chains, 2, 1000, "--chains");
  RequireEach(spec.time_steps, 10, 10000, "--time-steps");

  const int seeds = spec.quick ? std::min(spec.seeds, 2) : spec.seeds;
  const std::vector<std::string> configs = spec.quick ? std::vector<std::string>{"default"} : spec.configs;
  const std::vector<int> centres = spec.quick ? std::vector<int>{5, 8} : spec.rbf_centres;
  const std::vector<int> chains = spec.quick ? std::vector<int>{2, 4} : spec.chains;
  const std::vector<int> rates = spec.quick ? std::vector<int>{120} : spec.time_steps;

  auto grid = GridCombinations(spec.grid);
  if (!spec.ablation.empty()) {
    // The modes set these three; a set or grid of them would be silently overridden.
    for (const auto* list : {&spec.set, &spec.grid})
      for (const auto& [name, value] : *list)
        if (const std::string path = learning::SettingPath(name);
            path == "value.model_prior.enabled" || path == "trainer.td_learning" || path == "trainer.model_refit")
          throw SweepError("--ablation sets value.model_prior.enabled, trainer.td_learning and trainer.model_refit "
                           "itself; drop --" + std::string(list == &spec.set ? "set" : "grid") + " " + name + "=" +
                           value);
    grid = WithAblation(grid, spec.ablation);
  }

  // Load (and check) every scene first: a bad file or setting fails before any run.
  for (const auto& ref : spec.scenes) {
    if (before_load) before_load();
    const auto& scene = *cache.Get(ref).scene;
    for (const auto& c : configs)
      for (const auto& [overrides, label] : grid) {
        RunSpec probe;
        probe.scene = ref;
        probe.config = c;
        probe.overrides = spec.set;
        probe.overrides.insert(probe.overrides.end(), overrides.begin(), overrides.end());
        try {
          ResolveConfig(scene, probe);
        } catch (const std::invalid_argument& e) {
          throw SweepError(e.what());
        }
      }
  }

  std::vector<SweepGroup> groups;
  auto add = [&](std::vector<RunSpec> specs, int threads, std::string label, bool alone) {
    groups.push_back({std::move(label), threads, alone, std::move(specs)});
  };
  for (const auto& ref : spec.scenes) {
    const auto& scene = *cache.Get(ref).scene;
    for (const auto& backend : spec.backends) {
      if (sim::PlantNeedsWorld(backend) && !scene.world.present) continue;
      for (const auto& config : configs)
        for (const auto& planner : spec.planners)
          for (const auto& [overrides, label] : grid) {
            RunSpec base;
            base.scene = ref;
            base.backend = backend;
            base.config = config;
            base.overrides = spec.set;
            base.overrides.emplace_back("planner", planner);
            base.overrides.insert(base.overrides.end(), overrides.begin(), overrides.end());
            if (spec.quick) base.overrides.emplace_back("max_iterations", "4");
            const std::string& name = spec.variant;
            base.variant = name.empty() && label.empty() ? "-" : name + (name.empty() || label.empty() ? "" : ",") + label;
            add(Seeds(base, seeds), spec.threads, scene.name + " " + backend + " " + config + " " + planner, false);
          }
    }
  }
  if (spec.family || spec.scenes.empty()) return groups;

  if (spec.thread_scaling && spec.threads > 1) {
    // The same seeds on one thread and on `threads`, each a batch of its own.
    const auto& scene = *cache.Get(spec.scenes.front()).scene;
    RunSpec base;
    base.scene = spec.scenes.front();
    base.backend = scene.world.present ? "bullet" : "analytic";
    base.overrides = spec.set;
    const int n = std::max(seeds, 2 * spec.threads);
    base.variant = "threads=1";
    add(Seeds(base, n), 1, "threads=1", true);
    base.variant = "threads=" + std::to_string(spec.threads);
    add(Seeds(base, n), spec.threads, base.variant, true);
  }
  if (spec.scaling) {
    // How time per solved task grows. For centres and time steps TD trials are forced
    // (early_stopping off) so that the learner's own cost shows.
    RunSpec base;
    base.scene = spec.scenes.front();
    base.backend = "analytic";
    base.overrides = spec.set;
    base.overrides.emplace_back("early_stopping", "false");
    if (spec.quick) base.overrides.emplace_back("max_iterations", "4");
    for (int c : centres) {
      auto s = base;
      s.overrides.emplace_back("rbf_centres", std::to_string(c));
      s.variant = "centres=" + std::to_string(c);
      add(Seeds(s, std::min(seeds, 5)), spec.threads, s.variant, false);
    }
    for (int r : rates) {
      auto s = base;
      s.overrides.emplace_back("time_step", Shortest(1.0 / r));
      s.variant = "dt=1/" + std::to_string(r);
      add(Seeds(s, std::min(seeds, 5)), spec.threads, s.variant, false);
    }
    for (int n : chains) {
      RunSpec s;
      s.scene = "chain" + std::to_string(n);  // as shipped: the chain's cost, not TD's
      s.backend = "analytic";
      s.overrides = spec.set;
      s.overrides.emplace_back("max_iterations", "3");
      s.variant = "locations=" + std::to_string(n);
      add(Seeds(s, std::min(seeds, 3)), spec.threads, s.variant, false);
    }
  }
  return groups;
}

RunRecord RunCached(SceneCache& scenes, const RunSpec& spec, const std::atomic<bool>* stop) {
  const SceneEntry& entry = scenes.Get(spec.scene);
  ExecuteOptions options;
  options.routes = entry.routes;  // one route check per scene, not per run
  options.stop = stop;            // every run ends within a control step of a stop
  RunOutput out = Execute(entry.scene, spec, options);
  Tag(out.record, entry);
  return out.record;
}

namespace {

std::string Scalar(const nlohmann::json& v, const std::string& key) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return Shortest(v.get<double>());
  throw SweepError("sweep: '" + key + "' values must be text, numbers or true/false, got " + v.dump());
}

std::vector<std::pair<std::string, std::string>> Pairs(const nlohmann::json& v, const std::string& key, bool lists) {
  std::vector<std::pair<std::string, std::string>> out;
  auto value = [&](const nlohmann::json& x) {
    if (!lists || !x.is_array()) return Scalar(x, key);
    std::string joined;
    for (const auto& item : x) joined += (joined.empty() ? "" : ",") + Scalar(item, key);
    return joined;
  };
  if (v.is_object()) {
    for (const auto& [name, x] : v.items()) out.emplace_back(name, value(x));
  } else if (v.is_array()) {
    for (const auto& item : v) {
      if (!item.is_array() || item.size() != 2 || !item[0].is_string())
        throw SweepError("sweep: '" + key + "' items must be [name, value] pairs, got " + item.dump());
      out.emplace_back(item[0].get<std::string>(), value(item[1]));
    }
  } else {
    throw SweepError("sweep: '" + key + "' must be an object or a list of [name, value] pairs");
  }
  return out;
}

template <class T>
T Get(const nlohmann::json& j, const char* key) {
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw SweepError(std::string("sweep: '") + key + "' has the wrong type: " + j.at(key).dump());
  }
}

}  // namespace

SweepSpec SweepSpecFromJson(const nlohmann::json& j) {
  static const std::vector<std::string> keys = {"scenes",  "family",     "backends", "configs",        "planners",
                                                "set",     "grid",       "ablation", "variant",        "seeds",
                                                "threads", "quick",      "scaling",  "thread_scaling", "rbf_centres",
                                                "time_steps", "chains"};
  if (!j.is_object()) throw SweepError("sweep: expected an object");
  for (const auto& [key, value] : j.items())
    if (std::ranges::find(keys, key) == keys.end())
      throw SweepError("sweep: unknown key '" + key + "'" + sim::DidYouMean(key, keys) + " (" + Join(keys) + ")");
  SweepSpec s;
  if (j.contains("family")) {
    const auto& f = j.at("family");
    if (!f.is_object() || !f.contains("name")) throw SweepError("sweep: 'family' must be {name, split, instances}");
    s.family = true;
    s.scenes = FamilyInstances(Get<std::string>(f, "name"), f.contains("split") ? Get<std::string>(f, "split") : "test",
                               f.contains("instances") ? Get<int>(f, "instances") : 50);
    if (j.contains("scenes")) throw SweepError("sweep: give 'scenes' or 'family', not both");
  } else {
    if (!j.contains("scenes")) throw SweepError("sweep: 'scenes' (or 'family') is required");
    s.scenes = Get<std::vector<std::string>>(j, "scenes");
  }
  if (j.contains("backends")) s.backends = Get<std::vector<std::string>>(j, "backends");
  if (j.contains("configs")) s.configs = Get<std::vector<std::string>>(j, "configs");
  if (j.contains("planners")) s.planners = Get<std::vector<std::string>>(j, "planners");
  if (j.contains("set")) s.set = Pairs(j.at("set"), "set", false);
  if (j.contains("grid")) s.grid = Pairs(j.at("grid"), "grid", true);
  if (j.contains("ablation")) {
    const auto& a = j.at("ablation");
    s.ablation = a.is_boolean() ? (a.get<bool>() ? DefaultAblationModes() : std::vector<std::string>{})
                                : Get<std::vector<std::string>>(j, "ablation");
  }
  if (j.contains("variant")) s.variant = Get<std::string>(j, "variant");
  if (j.contains("seeds")) s.seeds = Get<int>(j, "seeds");
  if (j.contains("threads")) s.threads = Get<int>(j, "threads");
  if (j.contains("quick")) s.quick = Get<bool>(j, "quick");
  if (j.contains("scaling")) s.scaling = Get<bool>(j, "scaling");
  if (j.contains("thread_scaling")) s.thread_scaling = Get<bool>(j, "thread_scaling");
  if (j.contains("rbf_centres")) s.rbf_centres = Get<std::vector<int>>(j, "rbf_centres");
  if (j.contains("time_steps")) s.time_steps = Get<std::vector<int>>(j, "time_steps");
  if (j.contains("chains")) s.chains = Get<std::vector<int>>(j, "chains");
  return s;
}

}  // namespace anticipate::experiment
