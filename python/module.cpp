// The extension module anticipate._anticipate: scenes, the environment core and the
// solver, with numpy arrays. The public API (anticipate.Env, spaces, solve) is the
// Python package around it (python/anticipate/). pybind11 turns std::invalid_argument
// into ValueError and std::logic_error/std::runtime_error into RuntimeError.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <functional>
#include <filesystem>
#include <mutex>
#include <thread>

#include "experiment/ablation.h"
#include "experiment/aggregate.h"
#include "experiment/execute.h"
#include "experiment/executor.h"
#include "experiment/family_report.h"
#include "experiment/sweep.h"
#include "python/env.h"
#include "python/vector_env.h"
#include "render/png.h"
#include "scenes/embedded_scenes.h"
#include "scenes/families.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_ref.h"
#include "sim/plants.h"
#include "sim/simulator.h"

namespace py = pybind11;

namespace anticipate::python {
namespace {

// A compiled scene as Python holds it (pybind11 has no holder for shared_ptr<const T>).
struct SceneHandle {
  std::shared_ptr<const scenes::Scene> scene;
};

py::dict PolytopeDict(const sim::Polytope& p) {
  py::list constraints;
  for (const auto& c : p.constraints) constraints.append(py::dict(py::arg("a") = c.a, py::arg("lo") = c.lo, py::arg("hi") = c.hi));
  return py::dict(py::arg("lo") = p.box.lo, py::arg("hi") = p.box.hi, py::arg("constraints") = constraints);
}

py::list Locations(const SceneHandle& h) {
  py::list out;
  for (const auto& z : h.scene->automaton.locations)
    out.append(py::dict(py::arg("name") = z.name, py::arg("A") = z.A, py::arg("B") = z.B, py::arg("c") = z.c,
                        py::arg("invariant") = PolytopeDict(z.InvariantSet())));
  return out;
}

py::list Transitions(const SceneHandle& h) {
  const sim::HybridAutomaton& ha = h.scene->automaton;
  py::list out;
  for (std::size_t t = 0; t < ha.transitions.size(); ++t) {
    const sim::Transition& tr = ha.transitions[t];
    py::list actions;
    for (const auto& a : tr.reset.actions) actions.append(py::make_tuple(sim::ToString(a.verb), a.object));
    out.append(py::dict(py::arg("from") = tr.from, py::arg("to") = tr.to,
                        py::arg("label") = ha.TransitionLabel(static_cast<int>(t)),
                        py::arg("guard") = PolytopeDict(ha.Guard(static_cast<int>(t))),
                        py::arg("reset") = py::dict(py::arg("map") = tr.reset.map, py::arg("offset") = tr.reset.offset,
                                                    py::arg("actions") = actions)));
  }
  return out;
}

py::dict Sga(const SceneHandle& h) {
  const learning::SubgoalAutomaton& sga = h.scene->sga;
  py::list states, edges;
  for (const auto& s : sga.states) {
    const char* kind = s.kind == learning::SgaState::Kind::kStart   ? "start"
                       : s.kind == learning::SgaState::Kind::kFinal ? "final"
                                                                    : "guard";
    states.append(py::dict(py::arg("name") = s.name, py::arg("kind") = kind, py::arg("transition") = s.transition,
                           py::arg("location") = s.location));
  }
  for (const auto& e : sga.edges)
    edges.append(py::dict(py::arg("from") = e.from, py::arg("to") = e.to, py::arg("location") = e.location,
                          py::arg("transition") = e.transition));
  return py::dict(py::arg("states") = states, py::arg("edges") = edges);
}

py::object JsonToPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

py::array_t<double> Matrix2(const std::vector<sim::TrajectoryPoint>& points, bool states, int width) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(width)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const sim::Vector& v = states ? points[i].x : points[i].u;
    for (int k = 0; k < width; ++k) m(i, k) = v[k];
  }
  return a;
}

// Checks and copies an action: a 1-D array of `n` numbers (lists and ints are converted).
sim::Vector ActionOf(const py::handle& action, int n) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(action);
  } catch (const py::error_already_set&) {
    a = {};
  }
  if (!a) throw std::invalid_argument("step: action must be an array of " + std::to_string(n) + " numbers");
  if (a.ndim() != 1 || a.shape(0) != n) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += std::to_string(a.shape(d)) + (a.ndim() == 1 || d + 1 < a.ndim() ? "," : "");
    throw std::invalid_argument("step: action must have shape (" + std::to_string(n) + ",), got " + shape + ")");
  }
  sim::Vector v(n);
  std::memcpy(v.data(), a.data(), sizeof(double) * n);
  return v;
}

py::array_t<double> ArrayOf(const sim::Vector& v) {
  py::array_t<double> a(v.size());
  std::memcpy(a.mutable_data(), v.data(), sizeof(double) * v.size());
  return a;
}

py::dict Observation(const sim::Vector& x, int location) {
  return py::dict(py::arg("x") = ArrayOf(x), py::arg("location") = location);
}


template <typename T, typename S>
py::array_t<T> Array1(const std::vector<S>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  T* d = a.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i) d[i] = static_cast<T>(v[i]);
  return a;
}

py::array_t<double> Array2(const sim::Matrix& m) {
  py::array_t<double> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index k = 0; k < m.cols(); ++k) r(i, k) = m(i, k);
  return a;
}

// Gymnasium's vector infos: per key an array over the environments and "_key", the
// mask of the environments that have it (all, for these keys).
void PutInfo(py::dict& infos, const char* key, py::object value, const py::object& mask) {
  infos[key] = std::move(value);
  infos[(std::string("_") + key).c_str()] = mask;
}

py::tuple VectorResult(const VectorEnv& venv, const VectorStep& s, bool reset) {
  py::dict obs(py::arg("x") = Array2(s.x), py::arg("location") = Array1<std::int64_t>(s.location));
  py::array_t<bool> all(static_cast<py::ssize_t>(s.location.size()));
  std::fill(all.mutable_data(), all.mutable_data() + all.size(), true);
  py::dict infos;
  PutInfo(infos, "time", Array1<double>(s.time), all);
  if (reset) {
    sim::Matrix targets(venv.count(), venv.env(0).target().size());
    for (int i = 0; i < venv.count(); ++i) targets.row(i) = venv.env(i).target().transpose();
    PutInfo(infos, "target", Array2(targets), all);
    return py::make_tuple(obs, infos);
  }
  PutInfo(infos, "success", Array1<bool>(s.success), all);
  PutInfo(infos, "left_invariant", Array1<bool>(s.left_invariant), all);
  PutInfo(infos, "held", Array1<bool>(s.held), all);
  PutInfo(infos, "transition", Array1<std::int64_t>(s.transition), all);
  PutInfo(infos, "autoreset", Array1<bool>(s.autoreset), all);
  if (venv.mode() == AutoresetMode::kSameStep) {
    bool any = false;
    for (auto f : s.final_mask) any = any || f;
    if (any) {
      py::dict final_obs(py::arg("x") = Array2(s.final_x), py::arg("location") = Array1<std::int64_t>(s.final_location));
      PutInfo(infos, "final_obs", final_obs, Array1<bool>(s.final_mask));
    }
  }
  return py::make_tuple(obs, Array1<double>(s.reward), Array1<bool>(s.terminated), Array1<bool>(s.truncated), infos);
}

// The options EnvCore and VectorEnvCore take, in the order of their Python signatures.
EnvOptions MakeEnvOptions(const std::string& backend, int location, int transition, std::optional<sim::Vector> target,
                          double time_step, double time_limit, std::optional<bool> random_start, std::uint64_t seed,
                          int width, int height, const std::string& config, const std::string& invariant_exit) {
  EnvOptions o;
  o.invariant_exit = invariant_exit;
  o.backend = backend;
  o.config = config;
  o.location = location;
  o.transition = transition;
  o.target = std::move(target);
  o.time_step = time_step;
  o.time_limit = time_limit;
  o.random_start = random_start;
  o.seed = seed;
  o.width = width;
  o.height = height;
  return o;
}


// Runs `work` on a thread of its own while this one (Python runs signal handlers on
// the main thread only) takes the GIL every 50 ms for PyErr_CheckSignals and sets
// `stop` on a KeyboardInterrupt, which stays set on this thread. Called with the GIL
// held; other Python threads run meanwhile. Returns what `work` threw.
std::exception_ptr RunStoppable(std::atomic<bool>& stop, const std::function<void()>& work) {
  std::exception_ptr failure;
  py::gil_scoped_release release;
  std::mutex mutex;
  std::condition_variable finished_changed;
  bool finished = false;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex);
    finished = true;
    finished_changed.notify_all();
  });
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex);
    if (finished_changed.wait_for(lock, std::chrono::milliseconds(50), [&] { return finished; })) break;
    lock.unlock();
    if (stop) continue;
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) stop = true;
  }
  worker.join();
  return failure;
}

// Rethrows what RunStoppable's work threw: a stop as the callback's exception (when
// one stopped it) or KeyboardInterrupt; anything else as itself. A signal that came as
// the work finished is raised too.
void RaiseFailure(const std::exception_ptr& failure, const std::exception_ptr& callback_error) {
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const sim::Stopped&) {
      if (callback_error) std::rethrow_exception(callback_error);
      if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
  }
  if (PyErr_Occurred()) throw py::error_already_set();
}

}  // namespace
}  // namespace anticipate::python

PYBIND11_MODULE(_anticipate, m) {
  using namespace anticipate;
  using namespace anticipate::python;
  m.doc() = "Anticipate's C++ core: scenes, the environment core and the solver (see the anticipate package)";

  py::class_<SceneHandle>(m, "Scene", "A compiled, immutable scene (load_scene, family)")
      .def_property_readonly("name", [](const SceneHandle& h) { return h.scene->name; })
      .def_property_readonly("path", [](const SceneHandle& h) { return h.scene->path; },
                             "the reference it was loaded from (file, embedded name or NAME:SPLIT:K)")
      .def_property_readonly("description", [](const SceneHandle& h) { return h.scene->description; })
      .def_property_readonly("has_world", [](const SceneHandle& h) { return h.scene->world.present; })
      .def_property_readonly("variables", [](const SceneHandle& h) {
        py::list out;
        for (const auto& v : h.scene->automaton.variables) out.append(py::dict(py::arg("name") = v.name, py::arg("unit") = v.unit));
        return out;
      }, "state variables (name, unit), in state order")
      .def_property_readonly("inputs", [](const SceneHandle& h) {
        py::list out;
        for (const auto& u : h.scene->automaton.inputs)
          out.append(py::dict(py::arg("name") = u.name, py::arg("unit") = u.unit, py::arg("max") = u.max));
        return out;
      }, "inputs (name, unit, max: |u| <= max)")
      .def_property_readonly("locations", &Locations, "per location: name, flow xdot = A x + B u + c, invariant")
      .def_property_readonly("transitions", &Transitions, "per transition: from, to, label, guard (polytope), reset")
      .def_property_readonly("task", [](const SceneHandle& h) {
        const sim::Task& t = h.scene->automaton.task;
        return py::dict(py::arg("initial_location") = t.initial_location, py::arg("initial_state") = t.initial_state,
                        py::arg("final_location") = t.final_location,
                        py::arg("final_set") = py::dict(py::arg("lo") = t.final_set.lo, py::arg("hi") = t.final_set.hi));
      })
      .def_property_readonly("sga", &Sga, "the subgoal automaton: states (name, kind, transition, location) and edges")
      .def("yaml", [](const SceneHandle& h) { return scenes::WriteSceneYaml(h.scene->spec); },
           "the scene as a scene file (loads back to the identical scene)")
      .def_property_readonly("config_names", [](const SceneHandle& h) { return h.scene->ConfigNames(); })
      .def("settings", [](const SceneHandle& h, const std::string& config) {
        return JsonToPython(experiment::SettingsJson(h.scene->Config(config)));
      }, py::arg("config") = "default", "the learner settings of a named configuration, as the settings' tree of dicts (settings()[\"td\"][\"nu\"]; docs/deviations.md)")
      .def("__repr__", [](const SceneHandle& h) {
        return "<anticipate.Scene '" + h.scene->name + "' from '" + h.scene->path + "': " +
               std::to_string(h.scene->automaton.locations.size()) + " locations, " +
               std::to_string(h.scene->automaton.transitions.size()) + " transitions>";
      });

  m.def("load_scene", [](const std::string& ref) {
          // A shipped scene by name ("paper_arm2dof") where no such file exists.
          if (!std::filesystem::exists(ref) && ref.find('/') == std::string::npos && !scenes::IsFamilyRef(ref)) {
            const std::string* text = nullptr;
            try {
              text = &scenes::EmbeddedSceneText(ref);
            } catch (const std::invalid_argument&) {
            }
            if (text) return SceneHandle{scenes::LoadSceneFromString(*text, ref)};
          }
          return SceneHandle{scenes::LoadSceneRef(ref)};
        }, py::arg("path"),
        "A scene file, a shipped scene's name (paper_arm2dof, paper_arm1dof, two_balls2dof, arm3dof), a family "
        "instance NAME[:SPLIT]:K or chainN");
  m.def("family", [](const std::string& name, int instance, const std::string& split) {
          scenes::FindFamily(name);  // an unknown name: ValueError listing the known ones
          scenes::ParseSplit(split);
          if (instance < 0) throw std::invalid_argument("family: instance must be >= 0, got " + std::to_string(instance));
          return SceneHandle{scenes::LoadSceneRef(name + ":" + split + ":" + std::to_string(instance))};
        }, py::arg("name"), py::arg("instance"), py::arg("split") = "train",
        "Instance `instance` of task family `name` in split train or test (as NAME:SPLIT:K)");
  m.def("family_names", []() {
          std::vector<std::string> names;
          for (const auto& f : scenes::Families()) names.push_back(f->name());
          return names;
        });
  m.def("load_scene_text", [](const std::string& text, const std::string& origin) {
          return SceneHandle{scenes::LoadSceneFromString(text, origin)};
        }, py::arg("text"), py::arg("origin") = "<inline>", "A scene from YAML text");
  m.def("backends", []() { return sim::PlantNames(); }, "the plant backends, the default first");

  py::class_<Env>(m, "EnvCore", "The C++ core of anticipate.Env (use that)")
      .def(py::init([](const SceneHandle& scene, const std::string& backend, int location, int transition,
                       std::optional<sim::Vector> target, double time_step, double time_limit,
                       std::optional<bool> random_start, std::uint64_t seed, int width, int height, const std::string& config,
                       const std::string& invariant_exit) {
             const EnvOptions o = MakeEnvOptions(backend, location, transition, std::move(target), time_step, time_limit,
                                                 random_start, seed, width, height, config, invariant_exit);
             return std::make_unique<Env>(scene.scene, o);
           }),
           py::arg("scene"), py::arg("backend"), py::arg("location"), py::arg("transition"), py::arg("target"),
           py::arg("time_step"), py::arg("time_limit"), py::arg("random_start"), py::arg("seed"), py::arg("width"),
           py::arg("height"), py::arg("config"), py::arg("invariant_exit") = "model")
      .def("reset", [](Env& env, std::optional<std::uint64_t> seed, std::optional<int> location,
                       std::optional<sim::Vector> state) {
             env.Reset(seed, location, std::move(state));
             return py::make_tuple(Observation(env.State(), env.Location()),
                                   py::dict(py::arg("time") = 0.0, py::arg("target") = ArrayOf(env.target())));
           },
           py::arg("seed"), py::arg("location"), py::arg("state"))
      .def("step", [](Env& env, const py::handle& action) {
             const sim::Vector a = ActionOf(action, env.ActionDimension());
             StepResult r;
             {
               py::gil_scoped_release release;  // other Python threads run during the C++ step
               r = env.Step(a);
             }
             py::dict info(py::arg("success") = r.success, py::arg("left_invariant") = r.left_invariant, py::arg("held") = r.held,
                           py::arg("transition") = r.transition, py::arg("time") = env.episode_steps() * env.time_step());
             return py::make_tuple(Observation(r.x, r.location), r.reward, r.terminated, r.truncated, info);
           })
      .def("render", [](Env& env) {
        const render::Image image = env.Render();
        py::array_t<std::uint8_t> a({image.height, image.width, 3});
        std::memcpy(a.mutable_data(), image.rgb.data(), image.rgb.size());
        return a;
      })
      .def_property_readonly("state", [](const Env& env) { return ArrayOf(env.State()); })
      .def_property_readonly("location", &Env::Location)
      .def_property_readonly("action_low", [](const Env& env) { return ArrayOf(env.ActionLow()); })
      .def_property_readonly("action_high", [](const Env& env) { return ArrayOf(env.ActionHigh()); })
      .def_property_readonly("state_low", [](const Env& env) { return ArrayOf(env.StateLow()); })
      .def_property_readonly("state_high", [](const Env& env) { return ArrayOf(env.StateHigh()); })
      .def_property_readonly("target", [](const Env& env) { return ArrayOf(env.target()); })
      .def_property_readonly("time_step", &Env::time_step)
      .def_property_readonly("time_limit", &Env::time_limit)
      .def_property_readonly("transition", &Env::transition)
      .def_property_readonly("plant_steps", &Env::plant_steps)
      .def_property_readonly("location_count", [](const Env& env) { return env.scene().automaton.locations.size(); })
      .def_property_readonly("scene", [](const Env& env) { return SceneHandle{env.scene_ptr()}; });

  py::class_<VectorEnv>(m, "VectorEnvCore", "The C++ core of anticipate.VectorEnv (use that)")
      .def(py::init([](const SceneHandle& scene, const std::string& backend, int location, int transition,
                       std::optional<sim::Vector> target, double time_step, double time_limit,
                       std::optional<bool> random_start, std::uint64_t seed, int width, int height, const std::string& config,
                       int num_envs, int threads, const std::string& mode, const std::string& invariant_exit) {
             const EnvOptions o = MakeEnvOptions(backend, location, transition, std::move(target), time_step, time_limit,
                                                 random_start, seed, width, height, config, invariant_exit);
             AutoresetMode am;
             if (mode == "NextStep") am = AutoresetMode::kNextStep;
             else if (mode == "SameStep") am = AutoresetMode::kSameStep;
             else if (mode == "Disabled") am = AutoresetMode::kDisabled;
             else throw std::invalid_argument("VectorEnv: autoreset_mode must be NextStep, SameStep or Disabled, got " + mode);
             py::gil_scoped_release release;
             return std::make_unique<VectorEnv>(scene.scene, o, num_envs, threads, am);
           }),
           py::arg("scene"), py::arg("backend"), py::arg("location"), py::arg("transition"), py::arg("target"),
           py::arg("time_step"), py::arg("time_limit"), py::arg("random_start"), py::arg("seed"), py::arg("width"),
           py::arg("height"), py::arg("config"), py::arg("num_envs"), py::arg("threads"), py::arg("mode"),
           py::arg("invariant_exit") = "model")
      .def("reset", [](VectorEnv& venv, std::optional<std::uint64_t> seed, std::optional<std::vector<bool>> mask) {
             std::vector<std::uint8_t> m;
             if (mask) m.assign(mask->begin(), mask->end());
             VectorStep out;
             {
               py::gil_scoped_release release;
               venv.Reset(seed, mask ? &m : nullptr, out);
             }
             return VectorResult(venv, out, true);
           },
           py::arg("seed"), py::arg("mask"))
      .def("step", [](VectorEnv& venv, const py::handle& actions) {
             const int dim = venv.env(0).ActionDimension();
             py::array_t<double, py::array::c_style | py::array::forcecast> a;
             try {
               a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(actions);
             } catch (const py::error_already_set&) {
               a = {};
             }
             if (!a || a.ndim() != 2 || a.shape(0) != venv.count() || a.shape(1) != dim) {
               std::string shape = "not an array";
               if (a) {
                 shape = "(";
                 for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
                 shape += a.ndim() == 1 ? ",)" : ")";
               }
               throw std::invalid_argument("step: actions must have shape (" + std::to_string(venv.count()) + ", " +
                                           std::to_string(dim) + "), got " + shape);
             }
             VectorStep out;
             {
               py::gil_scoped_release release;  // the batch steps on the pool without the GIL
               venv.Step(a.data(), out);
             }
             return VectorResult(venv, out, false);
           })
      .def_property_readonly("num_envs", &VectorEnv::count)
      .def_property_readonly("threads", &VectorEnv::threads)
      .def_property_readonly("action_low", [](const VectorEnv& v) { return ArrayOf(v.env(0).ActionLow()); })
      .def_property_readonly("action_high", [](const VectorEnv& v) { return ArrayOf(v.env(0).ActionHigh()); })
      .def_property_readonly("state_low", [](const VectorEnv& v) { return ArrayOf(v.env(0).StateLow()); })
      .def_property_readonly("state_high", [](const VectorEnv& v) { return ArrayOf(v.env(0).StateHigh()); })
      .def_property_readonly("target", [](const VectorEnv& v) { return ArrayOf(v.env(0).target()); })
      .def_property_readonly("time_step", [](const VectorEnv& v) { return v.env(0).time_step(); })
      .def_property_readonly("time_limit", [](const VectorEnv& v) { return v.env(0).time_limit(); })
      .def_property_readonly("transition", [](const VectorEnv& v) { return v.env(0).transition(); })
      .def_property_readonly("location_count", [](const VectorEnv& v) { return v.env(0).scene().automaton.locations.size(); })
      .def_property_readonly("states", [](const VectorEnv& v) {
        sim::Matrix x(v.count(), v.env(0).scene().automaton.StateDimension());
        for (int i = 0; i < v.count(); ++i) x.row(i) = v.env(i).State().transpose();
        return Array2(x);
      });

  m.def("write_png", [](const std::string& path, py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast> image) {
          if (image.ndim() != 3 || image.shape(2) != 3)
            throw std::invalid_argument("write_png: image must have shape (height, width, 3)");
          render::Image out;
          out.height = static_cast<int>(image.shape(0));
          out.width = static_cast<int>(image.shape(1));
          out.rgb.assign(image.data(), image.data() + image.size());
          py::gil_scoped_release release;
          render::WritePng(path, out);
        }, py::arg("path"), py::arg("image"), "Writes an (H, W, 3) uint8 image as PNG (libpng, as the frames are)");

  m.def("_solve", [](const SceneHandle& scene, std::uint64_t seed, const std::string& backend, const std::string& config,
                     const std::vector<std::pair<std::string, std::string>>& overrides, int threads,
                     const py::object& progress) {
          experiment::RunSpec spec;
          spec.scene = scene.scene->path;
          spec.seed = seed;
          spec.backend = backend;
          spec.config = config;
          spec.overrides = overrides;
          std::string summary;
          std::vector<sim::TrajectoryPoint> trajectory;
          std::string trace;
          // Ctrl-C stops the run within a control step, in the route check as in learning:
          // the solve runs on a thread of its own while this one (Python runs signal
          // handlers on the main thread only) takes the GIL every 50 ms for
          // PyErr_CheckSignals and sets the run's stop flag on a KeyboardInterrupt.
          // `progress` is called after each trial; an exception from it stops the run too.
          std::atomic<bool> stop{false};
          std::exception_ptr callback_error;
          const auto& sga = scene.scene->sga;
          const std::exception_ptr failure = RunStoppable(stop, [&] {
            experiment::ResolveConfig(*scene.scene, spec);  // a bad config or setting: ValueError before any work
            const auto start = std::chrono::steady_clock::now();
            experiment::ExecuteOptions options;
            options.trial_threads = threads;  // a resource: the same result for any number
            options.stop = &stop;
            if (!progress.is_none())
              options.on_progress = [&](const learning::RunProgress& p) {
                if (stop) return;
                py::gil_scoped_acquire acquire;
                try {
                  progress(py::dict(py::arg("iteration") = p.iteration, py::arg("max_iterations") = p.max_iterations,
                                    py::arg("subtask") = p.subtask, py::arg("subtasks") = p.subtasks,
                                    py::arg("edge") = sga.states[sga.edges[p.edge].from].name + " -> " +
                                                      sga.states[sga.edges[p.edge].to].name,
                                    py::arg("trials") = p.trials, py::arg("steps") = p.steps,
                                    py::arg("sim_seconds") = p.sim_seconds));
                } catch (py::error_already_set&) {
                  callback_error = std::current_exception();
                  stop = true;
                }
              };
            experiment::RunOutput output = experiment::Execute(scene.scene, spec, options);
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            summary = experiment::SummaryJson(output, wall).dump();
            trajectory = output.result().trajectory;
            trace = std::move(output.trace_text);
          });
          RaiseFailure(failure, callback_error);
          const auto& ha = scene.scene->automaton;
          py::array_t<double> t(static_cast<py::ssize_t>(trajectory.size()));
          py::array_t<std::int64_t> location(static_cast<py::ssize_t>(trajectory.size()));
          for (std::size_t i = 0; i < trajectory.size(); ++i) {
            t.mutable_at(i) = trajectory[i].t;
            location.mutable_at(i) = trajectory[i].location;
          }
          py::dict traj(py::arg("t") = t, py::arg("location") = location,
                        py::arg("x") = Matrix2(trajectory, true, ha.StateDimension()),
                        py::arg("u") = Matrix2(trajectory, false, ha.InputDimension()));
          return py::make_tuple(summary, traj, trace);
        },
        py::arg("scene"), py::arg("seed"), py::arg("backend"), py::arg("config"), py::arg("overrides"),
        py::arg("threads") = 1, py::arg("progress") = py::none());

  m.def("_sweep", [](const std::string& spec_text, bool run) {
          // SweepError (an invalid_argument) and SceneError become ValueError.
          const experiment::SweepSpec spec = experiment::SweepSpecFromJson(nlohmann::json::parse(spec_text));
          std::atomic<bool> stop{false};
          experiment::SceneCache scenes;
          scenes.SetStopFlag(&stop);  // a family's route checks take seconds each
          nlohmann::json out;
          RaiseFailure(RunStoppable(stop, [&] {
                         const auto groups = experiment::ExpandSweep(spec, scenes, [&] {
                           if (stop) throw sim::Stopped();
                         });
                         out["groups"] = nlohmann::json::array();
                         for (const auto& g : groups) {
                           nlohmann::json specs = nlohmann::json::array();
                           for (const auto& s : g.specs) specs.push_back(experiment::ToJson(s));
                           out["groups"].push_back({{"label", g.label}, {"threads", g.threads}, {"alone", g.alone},
                                                    {"specs", specs}});
                         }
                         if (!run) return;
                         std::vector<experiment::RunRecord> records;
                         for (const auto& g : groups) {  // each group a batch, as bench runs a group alone
                           std::vector<experiment::RunRecord> batch(g.specs.size());
                           experiment::ThreadExecutor(g.threads).Run(
                               g.specs, [&](const experiment::RunSpec& s) { return experiment::RunCached(scenes, s, &stop); },
                               [&](const experiment::RunRecord& r) { batch.at(static_cast<std::size_t>(r.index)) = r; });
                           for (auto& r : batch) {
                             r.index = static_cast<int>(records.size());
                             records.push_back(std::move(r));
                           }
                         }
                         out["records"] = nlohmann::json::array();
                         for (const auto& r : records) out["records"].push_back(experiment::ToJson(r));
                         out["rows"] = experiment::AggregateRows(records);
                         out["ablation"] = experiment::AblationRows(records);
                         if (spec.family) out["families"] = experiment::FamilyRows(records);
                       }),
                       nullptr);
          return out.dump();
        },
        py::arg("spec"), py::arg("run") = true);

  m.def("_plant_step_rate", [](const SceneHandle& scene, const std::string& backend, double time_step, long steps) {
          py::gil_scoped_release release;
          return PlantStepRate(*scene.scene, backend, time_step, steps);
        },
        py::arg("scene"), py::arg("backend"), py::arg("time_step"), py::arg("steps"),
        "steps/s of bare C++ Plant::Step calls (for the binding-overhead benchmark)");
}
