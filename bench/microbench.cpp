// Micro-benchmarks: the learner's inner loop, the plants, grasps, rendering, PNG.
//   build/bench/anticipate_microbench [--benchmark_filter=Render]
#include <benchmark/benchmark.h>

#include <sstream>

#include <cstdlib>

#include "learning/random_features.h"
#include "learning/rbf.h"
#include "learning/route_feasibility.h"
#include "learning/td_learner.h"
#include "render/png.h"
#include "render/renderer.h"
#include "scenes/scene_loader.h"
#include "sim/analytic_plant.h"
#include "sim/bullet_plant.h"

namespace {

using namespace anticipate;

const scenes::Scene& Arm2dof() {
  static const scenes::Scene scene = *scenes::LoadScene(std::string(ANTICIPATE_SOURCE_DIR) + "/scenes/paper_arm2dof.yaml");
  return scene;
}

// RBF value plus gradient at 10^4 centres in 4-D (10 per dimension).
void BM_RbfValueGradient(benchmark::State& state) {
  const double cutoff = static_cast<double>(state.range(0));
  const learning::RbfNetwork net({sim::Vector::Zero(4), sim::Vector::Ones(4)}, {0, 1, 2, 3}, {10, 1.0, cutoff, true});
  const sim::Vector w = sim::Vector::Random(net.Size());
  sim::Vector x(4), g;
  int i = 0;
  for (auto _ : state) {
    x << 0.1 + 0.8 * (i % 97) / 97.0, 0.3, 0.5 + 0.3 * (i % 13) / 13.0, 0.7;
    benchmark::DoNotOptimize(net.Evaluate(w, x, &g, nullptr));
    ++i;
  }
  state.SetLabel("cut-off " + std::to_string(static_cast<int>(cutoff)) + " sigma");
}
BENCHMARK(BM_RbfValueGradient)->Arg(2)->Arg(3);

// One evaluation (value, dV/dx and dV/dw) against the state dimension d: the grid of
// Gaussians (8 per dimension, the default's 3-sigma cut-off: 7^d active centres) and
// 256 random Fourier features (256 x d). Arg: d.
template <class Make>
void EvaluateFeatures(benchmark::State& state, Make make) {
  const int d = static_cast<int>(state.range(0));
  std::vector<int> dims(d);
  for (int i = 0; i < d; ++i) dims[i] = i;
  const auto approximator = make(sim::Box{sim::Vector::Zero(d), sim::Vector::Ones(d)}, dims);
  const sim::Vector w = sim::Vector::Random(approximator.Size());
  sim::Vector x = sim::Vector::Constant(d, 0.41), g;
  learning::RbfFeatures f;
  int i = 0;
  for (auto _ : state) {
    x[0] = 0.1 + 0.8 * (i % 97) / 97.0;
    benchmark::DoNotOptimize(approximator.Evaluate(w, x, &g, &f));
    ++i;
  }
  state.SetLabel(std::to_string(approximator.Size()) + " weights");
}
void BM_GridEvaluate(benchmark::State& state) {
  EvaluateFeatures(state, [](const sim::Box& box, const std::vector<int>& dims) {
    return learning::RbfNetwork(box, dims, {8, 1.0, 3.0, true});
  });
}
BENCHMARK(BM_GridEvaluate)->DenseRange(2, 6)->Unit(benchmark::kMicrosecond);
void BM_RandomFeaturesEvaluate(benchmark::State& state) {
  EvaluateFeatures(state, [](const sim::Box& box, const std::vector<int>& dims) {
    return learning::RandomFeatures(box, dims, 256, 0.2, 1);
  });
}
BENCHMARK(BM_RandomFeaturesEvaluate)->DenseRange(2, 6)->Unit(benchmark::kMicrosecond);

// Learner steps (policy, reward, plant step, TD error, update) on the analytic 2-DOF
// plant in z3 (rotation with the ball), trials of 0.5 s towards a target never reached.
void RunLearnerSteps(benchmark::State& state, const learning::LearnerConfig& config) {
  const auto& scene = Arm2dof();
  sim::AnalyticPlant plant(scene.automaton);
  learning::ValueFunction v(scene.automaton, 2, config);
  sim::Vector target(4);
  target << 0.8, 1.0, 0.8, 1.0;
  v.SetTarget(target);
  const learning::SubtaskGoal goal{target, scene.automaton.Guard(5), sim::Vector::Constant(4, 1e-9)};
  learning::TrialOptions options;
  options.max_seconds = 0.5;
  sim::Vector entry(4);
  entry << 0.8, 0.0, 0.8, 0.0;
  long steps = 0;
  for (auto _ : state) steps += learning::RunTrial(plant, v, goal, entry, config, options).steps;
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

// Learning on Bullet: TD trials of 0.5 s in z1 (the arm's linear motion, no grasp)
// towards a target never reached, default configuration; each TD step is one control
// step (config.td.time_step of simulated time, several fixed physics steps).
void BM_LearnerStepBullet(benchmark::State& state) {
  const auto& scene = Arm2dof();
  const learning::LearnerConfig config = scene.Config("default");
  sim::BulletPlant plant(scene.automaton, scene.world);
  learning::ValueFunction v(scene.automaton, 0, config);
  const sim::Vector target = (sim::Vector(4) << 1.0, 0, 1.1, 0).finished();
  v.SetTarget(target);
  const learning::SubtaskGoal goal{target, scene.automaton.locations[0].InvariantSet(), sim::Vector::Constant(4, 1e-9)};
  learning::TrialOptions options;
  options.max_seconds = 0.5;
  const sim::Vector entry = (sim::Vector(4) << 0.8, 0, 1.1, 0).finished();
  long steps = 0;
  for (auto _ : state) steps += learning::RunTrial(plant, v, goal, entry, config, options).steps;
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LearnerStepBullet)->Unit(benchmark::kMillisecond);

// A batch of config.trainer.batches = parallel (config.trainer.trials trials of config.trainer.trial_seconds,
// default configuration, 2-DOF arm in z1, alternately from the entry and from points
// towards the target, which the tolerance never lets them reach) on fresh Bullet
// plants, 1 or 2 at once. Wall time: the ratio of the two is the speed-up.
void BM_ParallelBatchBullet(benchmark::State& state) {
  const auto& scene = Arm2dof();
  learning::LearnerConfig config = scene.Config("default");
  config.trainer.batches = "parallel";
  sim::BulletPlant plant(scene.automaton, scene.world);
  learning::ValueFunction v(scene.automaton, 0, config);
  const sim::Vector target = (sim::Vector(4) << 1.0, 0, 1.1, 0).finished();
  v.SetTarget(target);
  const learning::SubtaskGoal goal{target, scene.automaton.locations[0].InvariantSet(), sim::Vector::Constant(4, 1e-9)};
  const sim::Vector entry = (sim::Vector(4) << 0.8, 0, 1.1, 0).finished();
  std::vector<sim::Vector> starts;
  for (int j = 0; j < config.trainer.trials; ++j) starts.push_back(j % 2 ? entry : entry + 0.05 * j / config.trainer.trials * (target - entry));
  learning::TrialOptions options;
  options.max_seconds = config.trainer.trial_seconds;
  const int threads = static_cast<int>(state.range(0));
  long steps = 0;
  for (auto _ : state)
    for (const auto& t : learning::RunBatch(plant, v, goal, learning::StartsAt(starts), config, options, threads)) steps += t.result.steps;
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.SetLabel(std::to_string(config.trainer.trials) + " trials of " + std::to_string(static_cast<int>(config.trainer.trial_seconds)) +
                 " s, " + std::to_string(threads) + " thread(s)");
}
BENCHMARK(BM_ParallelBatchBullet)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// What a batch trial pays for its own world: a fresh 2-DOF Bullet plant, built and
// placed at the scene's initial state.
void BM_FreshBulletPlant(benchmark::State& state) {
  const sim::BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  for (auto _ : state) benchmark::DoNotOptimize(plant.Fresh());
}
BENCHMARK(BM_FreshBulletPlant)->Unit(benchmark::kMicrosecond);

// The same world stepped by bare stepSimulation calls, as many fixed steps per
// iteration as one control step of the learner takes: BM_LearnerStepBullet's steps/s
// over this one's steps/s is the learner's share of a learning step.
void BM_RawBulletControlStep(benchmark::State& state) {
  const auto& scene = Arm2dof();
  const double dt = scene.Config("default").td.time_step;
  sim::BulletPlant plant(scene.automaton, scene.world);
  plant.SetState(0, (sim::Vector(4) << 0.8, 0, 1.1, 0).finished());
  // Fixed steps per control step, on average (1/240 s steps into 0.01 s: 2.4).
  const long before = plant.PhysicsSteps();
  const int probe = 100;
  for (int k = 0; k < probe; ++k) plant.Step((sim::Vector(2) << 0.001, 0).finished(), dt);
  const double per_control_step = static_cast<double>(plant.PhysicsSteps() - before) / probe;
  long fixed = 0;
  for (auto _ : state) {
    plant.StepRaw(1);
    ++fixed;
  }
  state.counters["steps/s"] = benchmark::Counter(fixed / per_control_step, benchmark::Counter::kIsRate);
  std::ostringstream label;
  label << per_control_step << " fixed steps per control step";
  state.SetLabel(label.str());
}
BENCHMARK(BM_RawBulletControlStep);

// The default configuration: V_model plus a 2-D RBF over (phi, phi_B).
void BM_LearnerStepAnalytic(benchmark::State& state) { RunLearnerSteps(state, Arm2dof().Config("default")); }
BENCHMARK(BM_LearnerStepAnalytic)->Unit(benchmark::kMillisecond);

// An RBF over all four coordinates, 10 centres each (10^4 weights), cut-off 2 or 3 sigma.
void BM_LearnerStep10kCentres(benchmark::State& state) {
  learning::LearnerConfig config = Arm2dof().Config("paper");
  config.value.rbf.centres = 10;
  config.value.rbf.cutoff = static_cast<double>(state.range(0));
  RunLearnerSteps(state, config);
  state.SetLabel("cut-off " + std::to_string(state.range(0)) + " sigma");
}
BENCHMARK(BM_LearnerStep10kCentres)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

// The route check a solve of the paper's 2-DOF task makes before its first trial
// (upper.routes = model_feasible): every SGA route, checked by the sequence LP.
void BM_RouteCheckArm2dof(benchmark::State& state) {
  const auto& scene = Arm2dof();
  learning::SequenceLpOptions options;
  options.horizon = scene.Config("default").trainer.trial_seconds;
  int feasible = 0;
  for (auto _ : state) feasible = static_cast<int>(learning::CheckRoutes(scene.automaton, scene.sga, options).feasible_routes.size());
  state.SetLabel(std::to_string(feasible) + " feasible routes");
}
BENCHMARK(BM_RouteCheckArm2dof)->Unit(benchmark::kMicrosecond);

void BM_AnalyticPlantStep(benchmark::State& state) {
  sim::AnalyticPlant plant(Arm2dof().automaton);
  plant.SetState(1, (sim::Vector(4) << 0.8, 0, 0.8, 0).finished());
  const sim::Vector u = (sim::Vector(2) << 0.001, 0).finished();
  for (auto _ : state) plant.Step(u, 1.0 / 240);
}
BENCHMARK(BM_AnalyticPlantStep);

// One fixed physics step (1/240 s) of the 2-DOF world through the plant, no grasp.
void BM_BulletPlantStep(benchmark::State& state) {
  sim::BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  plant.SetState(0, (sim::Vector(4) << 0.8, 0, 1.1, 0).finished());
  sim::Vector u = (sim::Vector(2) << 0.001, 0).finished();
  int k = 0;
  for (auto _ : state) {
    u[0] = (k++ / 500) % 2 ? 0.05 : -0.05;  // keep clear of the joint limits
    plant.Step(u, 1.0 / 240);
  }
}
BENCHMARK(BM_BulletPlantStep);

// The same world, the same motors engaged, stepped by bare stepSimulation calls: the
// ratio BM_BulletPlantStep / BM_RawBulletStep is the plant's overhead.
void BM_RawBulletStep(benchmark::State& state) {
  sim::BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  plant.SetState(0, (sim::Vector(4) << 0.8, 0, 1.1, 0).finished());
  plant.Step((sim::Vector(2) << 0.001, 0).finished(), 1.0 / 240);  // engage the motors once
  for (auto _ : state) plant.StepRaw(1);
}
BENCHMARK(BM_RawBulletStep);

void BM_GraspAttachDetach(benchmark::State& state) {
  sim::BulletPlant plant(Arm2dof().automaton, Arm2dof().world);
  const sim::Vector at_ball = (sim::Vector(4) << 1.1, 0, 1.1, 0).finished();
  for (auto _ : state) {
    plant.SetState(0, at_ball);
    benchmark::DoNotOptimize(plant.Take(0));  // 12: attach
    benchmark::DoNotOptimize(plant.Take(2));  // 21: detach
  }
}
BENCHMARK(BM_GraspAttachDetach);

render::Snapshot BenchSnapshot() {
  render::Snapshot s;
  render::Shape table{render::Shape::Kind::kBox, {3, 3, 0.05}, {0, 0, -0.025}, Eigen::Quaterniond::Identity(), {0.55, 0.45, 0.35}};
  render::Shape boom{render::Shape::Kind::kBox, {1.3, 0.06, 0.04}, {0.6, 0, 0.14}, Eigen::Quaterniond::Identity(), {0.2, 0.4, 0.8}};
  render::Shape base{render::Shape::Kind::kCylinder, {0.08, 0.12, 0}, {0, 0, 0.06}, Eigen::Quaterniond::Identity(), {0.3, 0.3, 0.35}};
  render::Shape gripper{render::Shape::Kind::kBox, {0.05, 0.07, 0.1}, {0.8, 0, 0.07}, Eigen::Quaterniond::Identity(), {0.95, 0.8, 0.1}};
  render::Shape ball{render::Shape::Kind::kSphere, {0.035, 0, 0}, {0.8, 0, 0.035}, Eigen::Quaterniond::Identity(), {0.85, 0.1, 0.1}};
  s.shapes = {table, boom, base, gripper, ball};
  s.camera = {{0.75, -1.25, 1.15}, {0.5, 0.35, 0.0}, 55};
  s.location = 1;
  s.location_count = 4;
  s.ground_height = -0.051;
  return s;
}

void BM_RenderFrame(benchmark::State& state) {
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  render::Renderer renderer(640, 480);
  const render::Snapshot snap = BenchSnapshot();
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Render(snap));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// Render plus PNG encoding on the worker thread, as `solve --frames` does.
void BM_RenderFramePng(benchmark::State& state) {
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  render::Renderer renderer(640, 480);
  const render::Snapshot snap = BenchSnapshot();
  const std::string path = "/tmp/anticipate_bench_frame.png";
  {
    render::PngWriterThread writer;
    for (auto _ : state) writer.Push(path, renderer.Render(snap));
    writer.Finish();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFramePng)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PngEncode(benchmark::State& state) {
  render::Renderer renderer(640, 480);
  const render::Image image = renderer.Render(BenchSnapshot());
  for (auto _ : state) render::WritePng("/tmp/anticipate_bench_encode.png", image);
}
BENCHMARK(BM_PngEncode)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
