add_executable(anticipate main.cpp check_plan.cpp report.cpp solve.cpp crosscheck.cpp frames.cpp plots.cpp render_command.cpp
  bench.cpp settings_command.cpp family_command.cpp options.cpp)
target_link_libraries(anticipate PRIVATE anticipate_experiment anticipate_scene_snapshot anticipate_scenes anticipate_learning anticipate_plants anticipate_render anticipate_sim
  Boost::program_options nlohmann_json::nlohmann_json)
# Run folders (lock, staging, swap), stop signals, the progress line and the run-file readers.
target_sources(anticipate PRIVATE run_folder.cpp run_files.cpp stop.cpp progress.cpp)
if(TARGET anticipate_mpi)
  target_link_libraries(anticipate PRIVATE anticipate_mpi)
  target_compile_definitions(anticipate PRIVATE ANTICIPATE_HAVE_MPI=1)
endif()

# `anticipate --version`: the commit and the build options, as of this configure run
# (re-run cmake to refresh the commit after new commits; a build from a tree that is
# no git checkout says "unknown").
find_package(Git QUIET)
set(ANTICIPATE_GIT_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed ERROR_QUIET)
  if(NOT failed AND commit)
    set(ANTICIPATE_GIT_COMMIT ${commit})
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(changes)
      string(APPEND ANTICIPATE_GIT_COMMIT " with uncommitted changes")
    endif()
  endif()
endif()
set(ANTICIPATE_BUILD_OPTIONS "${CMAKE_BUILD_TYPE}, ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
foreach(option ANTICIPATE_MPI ANTICIPATE_PYTHON ANTICIPATE_SANITIZE ANTICIPATE_FUZZ)
  if(${option})
    string(APPEND ANTICIPATE_BUILD_OPTIONS ", ${option}=ON")
  else()
    string(APPEND ANTICIPATE_BUILD_OPTIONS ", ${option}=OFF")
  endif()
endforeach()
configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
target_sources(anticipate PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
