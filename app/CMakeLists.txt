add_executable(anticipate main.cpp check_plan.cpp report.cpp solve.cpp crosscheck.cpp frames.cpp plots.cpp render_command.cpp
  bench.cpp settings_command.cpp family_command.cpp options.cpp)
target_link_libraries(anticipate PRIVATE anticipate_experiment anticipate_scene_snapshot anticipate_scenes anticipate_learning anticipate_plants anticipate_render anticipate_sim
  Boost::program_options nlohmann_json::nlohmann_json)
# Run folders (lock, staging, swap), stop signals and the run-file readers.
target_sources(anticipate PRIVATE run_folder.cpp run_files.cpp stop.cpp)
if(TARGET anticipate_mpi)
  target_link_libraries(anticipate PRIVATE anticipate_mpi)
  target_compile_definitions(anticipate PRIVATE ANTICIPATE_HAVE_MPI=1)
endif()
