#pragma once
// Small automata built in code for the learning contract tests.
#include <string>

#include "sim/hybrid_automaton.h"

namespace anticipate::testing {

// A chain z1 -> ... -> zk over (x, y) in [0, k] x [-1, 1]: every location moves x
// (x' = u) and never y; z_i -> z_{i+1} is enabled at x in [i, i + 0.2], any y. The
// task runs from (0, 0) in z1 to x in [k - 0.6, k - 0.4] in zk.
inline sim::HybridAutomaton Chain(int k) {
  using sim::Matrix;
  using sim::Vector;
  sim::HybridAutomaton ha;
  ha.name = "chain" + std::to_string(k);
  ha.variables = {{"x", "m"}, {"y", "m"}};
  ha.inputs = {{"u", "m/s", 1.0}};
  const Matrix B = (Matrix(2, 1) << 1.0, 0.0).finished();
  const sim::Box box{(Vector(2) << 0.0, -1.0).finished(), (Vector(2) << k, 1.0).finished()};
  for (int i = 1; i <= k; ++i) ha.locations.push_back({"z" + std::to_string(i), Matrix::Zero(2, 2), B, Vector::Zero(2), box, {}});
  for (int i = 1; i < k; ++i) {
    sim::Transition t;
    t.from = i - 1;
    t.to = i;
    t.guard_constraints = {{(Vector(2) << 1.0, 0.0).finished(), double(i), i + 0.2}};
    t.reset = {Matrix::Identity(2, 2), Vector::Zero(2), {}};
    ha.transitions.push_back(t);
  }
  ha.task = {0, Vector::Zero(2), k - 1, {(Vector(2) << k - 0.6, -1.0).finished(), (Vector(2) << k - 0.4, 1.0).finished()}};
  sim::Validate(ha);
  return ha;
}

}  // namespace anticipate::testing
