# The hybrid automaton, state sets and plants. Knows nothing of learning or rendering.
add_library(anticipate_sim
  expression.cpp
  polytope.cpp
  hybrid_automaton.cpp
  analytic_plant.cpp
  simulator.cpp)
target_include_directories(anticipate_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anticipate_sim PUBLIC Eigen3::Eigen)
