#include "learning/subgoal_selection.h"

#include <cmath>

namespace anticipate::learning {

SubgoalChoice SelectSubgoal(const sim::Polytope& set, const Vector& origin, const Matrix& basis,
                            const std::function<double(const Vector&)>& objective, int samples, int refine_steps,
                            sim::Rng& rng) {
  SubgoalChoice choice;
  const auto candidates = sim::SampleUniform(set, origin, basis, samples, rng);
  if (candidates.empty()) return choice;
  // Best sample; ties (within 1e-12, relative) broken uniformly at random.
  std::vector<double> values(candidates.size());
  double best = -INFINITY;
  // A NaN value ranks last; an infinite best ties only with itself.
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const double v = objective(candidates[i]);
    best = std::max(best, values[i] = std::isnan(v) ? -INFINITY : v);
  }
  std::vector<int> ties;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (values[i] == best || values[i] >= best - 1e-12 * (1.0 + std::abs(best))) ties.push_back(static_cast<int>(i));
  const int pick = ties[std::uniform_int_distribution<int>(0, static_cast<int>(ties.size()) - 1)(rng)];
  choice.found = true;
  choice.state = candidates[pick];
  choice.value = values[pick];
  if (ties.size() > 1 || refine_steps == 0) return choice;  // a flat objective: keep the random pick

  // Pattern search along the basis directions, halving the step on no improvement.
  double step = 0;
  for (int d = 0; d < set.box.Dimension(); ++d) step = std::max(step, set.box.hi[d] - set.box.lo[d]);
  step *= 0.05;
  for (int halving = 0, evaluations = 0; halving < refine_steps && evaluations < 100000;) {
    bool improved = false;
    for (int i = 0; i < basis.cols(); ++i)
      for (double sign : {1.0, -1.0}) {
        const Vector trial = choice.state + sign * step * basis.col(i);
        if (!set.Contains(trial)) continue;
        const double v = objective(trial);
        ++evaluations;
        if (v > choice.value) {
          choice.state = trial;
          choice.value = v;
          improved = true;
        }
      }
    if (!improved) {
      step *= 0.5;
      ++halving;
    }
  }
  return choice;
}

}  // namespace anticipate::learning
