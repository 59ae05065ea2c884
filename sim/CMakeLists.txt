# The hybrid automaton, state sets and plants. Knows nothing of learning or rendering.
add_library(anticipate_sim
  expression.cpp
  polytope.cpp
  hybrid_automaton.cpp
  analytic_plant.cpp
  simulator.cpp
  world.cpp
  observables.cpp
  kinematic_tree.cpp
  crosscheck.cpp
  names.cpp)
target_include_directories(anticipate_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anticipate_sim PUBLIC Eigen3::Eigen)

# The physics plant, its own target so that nothing else links Bullet. Debian ships
# float and double Bullet builds that are not ABI-compatible; we use the double one
# (bullet-float64, compiled with -DBT_USE_DOUBLE_PRECISION, from its pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
add_library(anticipate_bullet bullet_plant.cpp)
target_link_libraries(anticipate_bullet PUBLIC anticipate_sim PRIVATE PkgConfig::BULLET)

# The registry of plants (sim/plants.h): the one target that knows every backend.
add_library(anticipate_plants plants.cpp)
target_link_libraries(anticipate_plants PUBLIC anticipate_sim PRIVATE anticipate_bullet)
