#pragma once
// The sequence LP of one planned sequence, re-planned from each subtask's actual entry
// at a cost that does not grow with the sequence's length.
//
// Solving the whole rest of a sequence from every entry costs about the rest's length
// squared per subtask (CLP's factorisations and dual simplex), so a chain of n subtasks
// costs n^3. Here a rest longer than `whole_up_to` steps is planned over its next
// `window` steps only, the last of them ending on the reference: the point of the last whole
// plan (Begin, or a whole re-plan). The reference's rest holds from that point, so a
// window that has a plan proves the whole rest has one, as the whole LP would.
//
// What is given up, and only for rests longer than whole_up_to: the first subgoal no
// longer sees guards more than `window` steps ahead except through the reference's
// point, and the margin reported beyond the window is the reference's, not a fresh
// one (a measured deviation that grew since the reference only narrows the window's
// margins). Where no window plan exists (the entry moved beyond what the reference
// allows, or a candidate first end needs a different rest), the whole rest is solved
// as before, and a whole plan of the rest becomes the new reference. Rests no longer
// than whole_up_to, and every whole plan, are exactly PlanSequenceLp's.
#include <functional>
#include <optional>
#include <vector>

#include "learning/sequence_lp.h"

namespace anticipate::learning {

class RecedingPlan {
 public:
  // PlanSequenceLp with the caller's options and fallbacks.
  using Solver = std::function<SequenceLpResult(const std::vector<SequenceStep>& steps, const Vector& entry,
                                                const std::optional<Vector>& first_end,
                                                const std::optional<Vector>& last_end)>;
  // Longest rest solved whole: no sequence of the paper's scenes or of the families is
  // longer (arm3dof's longest planned route has 14 steps), so theirs are unchanged.
  static constexpr int kWholeUpTo = 16;
  // Steps of a window past that: enough for a guard's demand to reach back to the
  // subtask that can still meet it in the scenes there are, few enough to stay cheap.
  static constexpr int kWindow = 8;

  // window <= 1: every rest is solved whole (today's cost, for comparison).
  explicit RecedingPlan(Solver solver, int window = kWindow, int whole_up_to = kWholeUpTo);

  // A new sequence: its whole plan from `entry`, kept as the reference when it has one.
  SequenceLpResult Begin(const std::vector<SequenceStep>& steps, const Vector& entry);
  // A new sequence whose whole plan from `entry` is known already (the same LP solved
  // elsewhere): kept as the reference, not solved again.
  void Adopt(const std::vector<SequenceStep>& steps, const Vector& entry, const SequenceLpResult& plan);
  // Without a plan yet: the sequence to plan, no reference.
  void Reset(const std::vector<SequenceStep>& steps);
  const std::vector<SequenceStep>& steps() const { return steps_; }

  // The rest from steps()[first], at `entry` (with `first_end`, its first end fixed, as
  // PlanSequenceLp's). With a window, the result's subgoals and step_margins cover the
  // window only (its last the reference's point); margin covers the whole rest.
  SequenceLpResult Rest(int first, const Vector& entry, const std::optional<Vector>& first_end = std::nullopt);

  // The solver's options changed (a measured deviation): a plan solved before is not
  // reused as it stands (the reference still bounds the windows).
  void OptionsChanged() { reuse_ = false; }

  // How often each kind of LP was solved, for tests and benchmarks.
  long whole_solves() const { return whole_solves_; }
  long window_solves() const { return window_solves_; }

 private:
  SequenceLpResult Whole(int first, const Vector& entry, const std::optional<Vector>& first_end);

  Solver solver_;
  int window_, whole_up_to_;
  std::vector<SequenceStep> steps_;
  // The last whole plan without a fixed first end: of the rest from steps_[reference_first_].
  bool has_reference_ = false;
  int reference_first_ = 0;
  Vector reference_entry_;
  SequenceLpResult reference_;
  bool reuse_ = false;  // reference_ is what Whole(reference_first_, reference_entry_) would return now
  long whole_solves_ = 0, window_solves_ = 0;
};

}  // namespace anticipate::learning
