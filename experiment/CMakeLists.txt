# Runs as data: RunSpec -> RunRecord (JSON lines), executors, aggregation, atomic
# output files. Sits above scenes/, learning/ and the plant registry; app/ and the
# bench use it.
add_library(anticipate_experiment atomic_file.cpp record.cpp executor.cpp aggregate.cpp family_report.cpp execute.cpp)
target_link_libraries(anticipate_experiment PUBLIC anticipate_scenes anticipate_learning anticipate_plants anticipate_sim nlohmann_json::nlohmann_json)
