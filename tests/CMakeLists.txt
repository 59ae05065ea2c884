find_package(GTest REQUIRED)
include(GoogleTest)

# Tests mirror the source folders: tests/sim/x_test.cpp tests sim/x.cpp.
file(GLOB_RECURSE ANTICIPATE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(anticipate_tests ${ANTICIPATE_TEST_SOURCES})
target_link_libraries(anticipate_tests PRIVATE anticipate_experiment anticipate_scenes anticipate_learning anticipate_plants anticipate_bullet anticipate_render anticipate_sim
  GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(anticipate_tests PRIVATE
  ANTICIPATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ANTICIPATE_BINARY="$<TARGET_FILE:anticipate>")
add_dependencies(anticipate_tests anticipate)
if(TARGET anticipate_mpi)  # the MPI sweep test runs mpirun
  set_source_files_properties(experiment/sweep_layout_test.cpp PROPERTIES
    COMPILE_DEFINITIONS "ANTICIPATE_MPIRUN=\"${MPIEXEC_EXECUTABLE}\"")
endif()
gtest_discover_tests(anticipate_tests DISCOVERY_TIMEOUT 60)
