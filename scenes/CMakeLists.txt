# Scenes: the spec (plain data), its validation, the compiled Scene, the YAML layer
# that reads and writes scene files (yaml-cpp stays private to this target), and the
# task families built on the shipped scenes.

# The shipped scene files, compiled in (scenes/embedded_scenes.h): families need no
# data files at run time and share one source of truth with scenes/*.yaml.
set(ANTICIPATE_EMBEDDED_SCENES "")
foreach(name paper_arm2dof paper_arm1dof two_balls2dof arm3dof tilted1dof)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${name}.yaml text)
  string(APPEND ANTICIPATE_EMBEDDED_SCENES "      {\"${name}\", R\"anticipate_yaml(${text})anticipate_yaml\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.yaml)
endforeach()
configure_file(embedded_scenes.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenes.cpp @ONLY)

add_library(anticipate_scenes
  scene.cpp validate.cpp chain.cpp
  yaml_field.cpp automaton_yaml.cpp world_yaml.cpp config_yaml.cpp scene_loader.cpp scene_writer.cpp
  families.cpp family_arm2dof.cpp family_carriage.cpp family_tilted.cpp family_two_balls.cpp feasibility.cpp scene_ref.cpp
  family_arm3dof.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenes.cpp)
target_link_libraries(anticipate_scenes PUBLIC anticipate_sim anticipate_learning PRIVATE yaml-cpp)

# The bridge from a scene to the renderer's snapshot (frames and Python's render()).
add_library(anticipate_scene_snapshot snapshot.cpp)
target_link_libraries(anticipate_scene_snapshot PUBLIC anticipate_scenes anticipate_render)
