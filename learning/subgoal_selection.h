#pragma once
// Paper Eq. 9: x_s = argmax over the guard of V_next(r(x)), by seeded uniform sampling
// of the candidate set plus a pattern search; ties broken at random with the
// given stream (the run's subgoal stream).
#include <functional>

#include "sim/polytope.h"

namespace anticipate::learning {

using sim::Matrix;
using sim::Vector;

struct SubgoalChoice {
  bool found = false;  // false: the candidate set is empty
  Vector state;
  double value = 0;    // objective at `state`
};

// Candidates: `set` ∩ {origin + basis w} (basis with orthonormal columns; the identity
// for the whole set). `objective` is V_next(r(x)).
SubgoalChoice SelectSubgoal(const sim::Polytope& set, const Vector& origin, const Matrix& basis,
                            const std::function<double(const Vector&)>& objective, int samples, int refine_steps,
                            sim::Rng& rng);

}  // namespace anticipate::learning
