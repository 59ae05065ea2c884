#pragma once
// The subgoal policy's settings (Eq. 9 and the sequence LP); read by the policies in
// learning/subgoal_policy.cpp.
#include <string>
#include <vector>

#include "learning/setting.h"

namespace anticipate::learning {

struct SubgoalSettings {
  // "whole_guard" (Eq. 9 over the whole guard), "reachable" (over what the location can
  // reach from its entry) or "sequence" (the sequence LP); SubgoalPolicyNames().
  std::string policy = "whole_guard";
  int samples = 4000;
  int refine_steps = 24;

  // Acts only under the Eq. 9 policies (whole_guard, reachable).
  struct Eq9 {
    bool skip_unreachable = false;
    template <class V>
    void Serialize(V& v) {
      v.Visit("skip_unreachable", skip_unreachable, "a subtask whose subgoal the model puts out of reach fails without training", "skip_unreachable");
    }
  } eq9;

  // Acts only under policy = sequence.
  struct Sequence {
    int candidates = 16;
    bool measured_margins = false;
    template <class V>
    void Serialize(V& v) {
      v.Visit("candidates", candidates, "Eq. 9 candidates ranked by V_next, each checked by the LP", "subgoal_candidates");
      v.Visit("measured_margins", measured_margins, "where a subtask is entered, each invariant slab's margin is at least twice how far the plant was measured to move what the model holds constant there (a carried object's lag)", "measured_margins");
    }
  } sequence;

  template <class V>
  void Serialize(V& v) {
    v.Visit("policy", policy, "how subgoals are chosen: whole_guard (Eq. 9 over the whole guard, the paper read literally), reachable (Eq. 9 over the guard within entry + what the location can move; subgoals first set backwards) or sequence (the subgoals of the rest of the sequence at once, from the actual entry, by the sequence LP, centred in guards; Eq. 9's V_next ranks candidates it allows; where the LP has no plan, the reachable rule). Flat aliases reachable_candidates, sequence_subgoals");
    v.Visit("samples", samples, "Eq. 9: uniform samples of the guard", "subgoal_samples");
    v.Visit("refine_steps", refine_steps, "Eq. 9: pattern-search halvings after sampling", "subgoal_refine_steps");
    v.Group("eq9", eq9, "policy", {"whole_guard", "reachable"});
    v.Group("sequence", sequence, "policy", {"sequence"});
  }
  void Validate() const;  // learning/subgoal_policy.cpp
};

}  // namespace anticipate::learning
