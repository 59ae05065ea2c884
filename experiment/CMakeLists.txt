# Runs as data: RunSpec -> RunRecord (JSON lines), executors, aggregation, atomic
# output files. Sits above scenes/, learning/ and the plant registry; app/ and the
# bench use it.
add_library(anticipate_experiment atomic_file.cpp record.cpp executor.cpp aggregate.cpp family_report.cpp ablation.cpp execute.cpp sweep.cpp)
target_link_libraries(anticipate_experiment PUBLIC anticipate_scenes anticipate_learning anticipate_plants anticipate_sim nlohmann_json::nlohmann_json)

# The MPI executor: the only target that sees <mpi.h> (the C API).
if(ANTICIPATE_MPI)
  add_library(anticipate_mpi mpi_executor.cpp)
  target_link_libraries(anticipate_mpi PUBLIC anticipate_experiment PRIVATE MPI::MPI_CXX nlohmann_json::nlohmann_json)
endif()
