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

// A hand x and the object it carries y: the model moves both with u (x' = y' = u,
// |u| <= 1 m/s) and holds x - y in [-0.01, 0.01] m, on [0, 2] m each. `gain` and `lag`
// make the truth: x' = gain u, and y trails x as a first-order lag, y' = (x - y) / lag,
// so at a steady speed w the object trails by lag * w. The task: from (0.2, 0.2) to
// about (1.5, 1.5).
inline sim::HybridAutomaton Carry(double gain = 1, double lag = 0) {
  using sim::Matrix;
  using sim::Vector;
  sim::HybridAutomaton ha;
  ha.name = "carry";
  ha.variables = {{"x", "m"}, {"y", "m"}};
  ha.inputs = {{"u", "m/s", 1.0}};
  Matrix A = Matrix::Zero(2, 2);
  Matrix B = (Matrix(2, 1) << 1, 1).finished();
  if (lag > 0) {
    A << 0, 0, 1 / lag, -1 / lag;
    B << gain, 0;
  }
  const sim::Box box{Vector::Zero(2), Vector::Constant(2, 2.0)};
  ha.locations = {{"carry", A, B, Vector::Zero(2), box, {{(Vector(2) << 1, -1).finished(), -0.01, 0.01}}}};
  ha.task = {0, (Vector(2) << 0.2, 0.2).finished(), 0,
             {(Vector(2) << 1.49, 1.48).finished(), (Vector(2) << 1.51, 1.52).finished()}};
  sim::Validate(ha);
  return ha;
}

// x'' = u over (x, v), |u| <= 1 N, in one location z1 on x in [0, 1] m, |v| <= 1 m/s;
// the task from rest at x = 0 to anywhere in z1 (callers narrow it).
inline sim::HybridAutomaton DoubleIntegrator(const std::string& name) {
  using sim::Matrix;
  using sim::Vector;
  sim::HybridAutomaton ha;
  ha.name = name;
  ha.variables = {{"x", "m"}, {"v", "m/s"}};
  ha.inputs = {{"u", "N", 1.0}};
  const Matrix A = (Matrix(2, 2) << 0, 1, 0, 0).finished();
  const Matrix B = (Matrix(2, 1) << 0, 1).finished();
  const sim::Box box{(Vector(2) << 0, -1).finished(), (Vector(2) << 1, 1).finished()};
  ha.locations.push_back({"z1", A, B, Vector::Zero(2), box, {}});
  ha.task = {0, Vector::Zero(2), 0, box};
  return ha;
}

// Two such locations: z1 -> z2 where x in [x_lo, x_hi] and v in [v_lo, v_hi] (a
// hand-over at speed); z2 moves as z1 does, or not at all. The task: from rest at x0
// in z1 to anywhere in z2.
inline sim::HybridAutomaton DoubleIntegratorHandover(const std::string& name, double x_lo, double x_hi, double v_lo,
                                                     double v_hi, bool z2_moves, double x0) {
  using sim::Matrix;
  using sim::Vector;
  sim::HybridAutomaton ha = DoubleIntegrator(name);
  sim::Location z2 = ha.locations[0];
  z2.name = "z2";
  if (!z2_moves) {
    z2.A = Matrix::Zero(2, 2);
    z2.B = Matrix::Zero(2, 1);
  }
  ha.locations.push_back(z2);
  sim::Transition t;
  t.from = 0;
  t.to = 1;
  t.guard_constraints = {{(Vector(2) << 1, 0).finished(), x_lo, x_hi}, {(Vector(2) << 0, 1).finished(), v_lo, v_hi}};
  t.reset = {Matrix::Identity(2, 2), Vector::Zero(2), {}};
  ha.transitions.push_back(t);
  ha.task = {0, (Vector(2) << x0, 0).finished(), 1, ha.locations[0].invariant};
  sim::Validate(ha);
  return ha;
}

}  // namespace anticipate::testing
