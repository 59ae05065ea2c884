# Scenes: the spec (plain data), its validation, the compiled Scene, and the YAML layer
# that reads and writes scene files (yaml-cpp stays private to this target).
add_library(anticipate_scenes
  scene.cpp validate.cpp chain.cpp
  yaml_field.cpp automaton_yaml.cpp world_yaml.cpp config_yaml.cpp scene_loader.cpp scene_writer.cpp)
target_link_libraries(anticipate_scenes PUBLIC anticipate_sim anticipate_learning PRIVATE yaml-cpp)
