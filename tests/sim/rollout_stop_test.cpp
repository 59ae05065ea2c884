// A stop request ends a rollout before its next step (sim::RolloutOptions::stop).
#include <gtest/gtest.h>

#include <atomic>

#include "sim/analytic_plant.h"
#include "sim/simulator.h"

namespace anticipate::sim {
namespace {

TEST(RolloutStop, TheStepAfterTheRequestIsNeverTaken) {
  HybridAutomaton ha;
  ha.variables = {{"x", "m"}};
  ha.inputs = {{"u", "m/s", 1.0}};
  ha.locations = {{"a", Matrix::Zero(1, 1), Matrix::Ones(1, 1), Vector::Zero(1),
                   {Vector::Zero(1), Vector::Constant(1, 100.0)}, {}}};
  ha.task = {0, Vector::Zero(1), 0, {Vector::Constant(1, 99.0), Vector::Constant(1, 100.0)}};
  Validate(ha);
  AnalyticPlant plant(ha);
  std::atomic<bool> stop{false};
  RolloutOptions options;
  options.time_step = 0.01;
  options.max_seconds = 50;
  options.stop = &stop;
  int steps = 0;
  const auto run = [&] {
    Rollout(
        plant, 0, Vector::Zero(1), ha.locations[0].InvariantSet(), 1, [](const Vector&) { return Vector::Ones(1); },
        [](const Vector&) { return false; },
        [&](const Vector&, const Vector&, const Vector&, bool, bool) {
          if (++steps == 7) stop = true;  // requested during step 7
        },
        options);
  };
  EXPECT_THROW(run(), Stopped);
  EXPECT_EQ(steps, 7);
  EXPECT_EQ(plant.Steps(), 7);
  // Unset, the same rollout runs to its end.
  stop = false;
  steps = -1000000;
  EXPECT_NO_THROW(run());
}

}  // namespace
}  // namespace anticipate::sim
