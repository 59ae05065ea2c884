# Google Benchmark micro-benchmarks. They report figures (and ratios against the
# limits in docs/results.md); no test asserts a time.
find_package(benchmark REQUIRED)
add_executable(anticipate_microbench microbench.cpp)
target_link_libraries(anticipate_microbench PRIVATE anticipate_scenes anticipate_learning anticipate_bullet
  anticipate_render anticipate_sim benchmark::benchmark)
target_compile_definitions(anticipate_microbench PRIVATE ANTICIPATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
