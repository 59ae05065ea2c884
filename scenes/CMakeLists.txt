# The scene-file loader (YAML): builds a sim::HybridAutomaton and the learner's settings.
add_library(anticipate_scenes scene_loader.cpp chain.cpp)
target_link_libraries(anticipate_scenes PUBLIC anticipate_sim anticipate_learning PRIVATE yaml-cpp)
