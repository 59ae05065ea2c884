#include "learning/receding_plan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace anticipate::learning {

namespace {

bool SameState(const Vector& a, const Vector& b) { return a.size() == b.size() && (a.array() == b.array()).all(); }

}  // namespace

RecedingPlan::RecedingPlan(Solver solver, int window, int whole_up_to)
    : solver_(std::move(solver)), window_(window), whole_up_to_(std::max(window, whole_up_to)) {
  if (!solver_) throw std::invalid_argument("RecedingPlan: no solver");
}

void RecedingPlan::Reset(const std::vector<SequenceStep>& steps) {
  steps_ = steps;
  has_reference_ = false;
  reuse_ = false;
}

void RecedingPlan::Adopt(const std::vector<SequenceStep>& steps, const Vector& entry, const SequenceLpResult& plan) {
  Reset(steps);
  if (!plan.feasible || plan.subgoals.size() != steps.size()) return;
  has_reference_ = true;
  reference_first_ = 0;
  reference_entry_ = entry;
  reference_ = plan;
  reuse_ = true;
}

SequenceLpResult RecedingPlan::Begin(const std::vector<SequenceStep>& steps, const Vector& entry) {
  Reset(steps);
  return Whole(0, entry, std::nullopt);
}

SequenceLpResult RecedingPlan::Whole(int first, const Vector& entry, const std::optional<Vector>& first_end) {
  // The same LP as the reference's: the same answer (CLP is deterministic), unsolved.
  if (!first_end && reuse_ && has_reference_ && first == reference_first_ && SameState(entry, reference_entry_))
    return reference_;
  const std::vector<SequenceStep> rest(steps_.begin() + first, steps_.end());
  SequenceLpResult plan = solver_(rest, entry, first_end, std::nullopt);
  ++whole_solves_;
  if (plan.feasible && !first_end) {
    has_reference_ = true;
    reference_first_ = first;
    reference_entry_ = entry;
    reference_ = plan;
    reuse_ = true;
  }
  return plan;
}

SequenceLpResult RecedingPlan::Rest(int first, const Vector& entry, const std::optional<Vector>& first_end) {
  const int size = static_cast<int>(steps_.size());
  if (first < 0 || first >= size) throw std::invalid_argument("RecedingPlan: no step " + std::to_string(first));
  const int last = first + window_ - 1;  // the window's last step, ending on the reference
  const bool windowed = window_ > 1 && size - first > whole_up_to_ && has_reference_ && first >= reference_first_ &&
                        !(first == reference_first_ && !first_end);  // the reference's own start: itself
  if (windowed) {
    const int at = last - reference_first_;
    const std::vector<SequenceStep> window(steps_.begin() + first, steps_.begin() + last + 1);
    SequenceLpResult plan = solver_(window, entry, first_end, reference_.subgoals[at]);
    ++window_solves_;
    if (plan.feasible) {
      // The rest past the window is the reference's: its margins count too.
      double margin = INFINITY;
      for (double m : plan.step_margins) margin = std::min(margin, m);
      for (std::size_t k = at; k < reference_.step_margins.size(); ++k) margin = std::min(margin, reference_.step_margins[k]);
      plan.margin = std::isfinite(margin) ? margin : 0.0;
      return plan;
    }
  }
  return Whole(first, entry, first_end);
}

}  // namespace anticipate::learning
