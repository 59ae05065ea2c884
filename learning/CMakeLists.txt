# Subgoal automaton, value iteration, RBF value functions, TD learning, the Run (Alg. 3).
# Sees plants only through sim/plant.h; never links Bullet.
add_library(anticipate_learning
  learner_config.cpp
  subgoal_automaton.cpp
  value_iteration.cpp
  rbf.cpp
  random_features.cpp
  linear_model.cpp
  value_function.cpp
  td_learner.cpp
  td_deviation.cpp
  td_update.cpp
  gain_actor.cpp
  subtask_trainer.cpp
  model_refit.cpp
  subgoal_selection.cpp
  planners.cpp
  value_store.cpp
  outcomes.cpp
  upper_layer.cpp
  subgoal_policy.cpp
  sequence_lp.cpp
  receding_plan.cpp
  route_feasibility.cpp
  location_models.cpp
  run.cpp)
find_package(Threads REQUIRED)  # parallel_batches: a batch's trials on std::threads
target_link_libraries(anticipate_learning PUBLIC anticipate_sim PRIVATE Threads::Threads)
# COIN-OR CLP solves the sequence LP (learning/sequence_lp.h); private to this target.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
target_link_libraries(anticipate_learning PRIVATE PkgConfig::CLP)
