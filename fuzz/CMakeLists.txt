# libFuzzer targets (configure with CC=clang CXX=clang++ -DANTICIPATE_FUZZ=ON; see
# scripts/fuzz.sh). The whole build is instrumented for coverage and ASan + UBSan by
# the top-level option; only the targets link libFuzzer's main. Each target builds
# only the libraries it needs: build them with `--target fuzz_scene ...`.
set(ANTICIPATE_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined)

add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE anticipate_scenes)

add_executable(fuzz_expression fuzz_expression.cpp)
target_link_libraries(fuzz_expression PRIVATE anticipate_sim)

# check, then a bounded solve on the analytic plant (no Bullet): numbers that pass
# `check` must not abort, overflow or turn NaN in a run.
add_executable(fuzz_solve fuzz_solve.cpp)
target_link_libraries(fuzz_solve PRIVATE anticipate_scenes anticipate_learning anticipate_sim)

# The readers of `anticipate render` (app/run_files.cpp, compiled in as the app has
# it): trajectory.csv and summary.json.
add_executable(fuzz_run_files fuzz_run_files.cpp ${PROJECT_SOURCE_DIR}/app/run_files.cpp)
target_link_libraries(fuzz_run_files PRIVATE anticipate_scenes anticipate_sim nlohmann_json::nlohmann_json)

foreach(target fuzz_scene fuzz_solve fuzz_expression fuzz_run_files)
  target_link_options(${target} PRIVATE ${ANTICIPATE_FUZZ_FLAGS})
endforeach()
