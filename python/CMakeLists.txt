# The Python module `anticipate`: the extension _anticipate (pybind11) inside the pure
# Python package python/anticipate/. The build tree is importable as is
# (PYTHONPATH=build/python); `cmake --install` puts the package into
# ANTICIPATE_PYTHON_INSTALL_DIR under the install prefix.
pybind11_add_module(_anticipate MODULE module.cpp env.cpp vector_env.cpp)
target_link_libraries(_anticipate PRIVATE anticipate_experiment anticipate_scene_snapshot anticipate_scenes anticipate_learning anticipate_plants
  anticipate_render anticipate_sim)
set_target_properties(_anticipate PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/anticipate)

set(ANTICIPATE_PYTHON_SOURCES __init__.py spaces.py env.py checker.py vector.py registry.py dataset.py)
foreach(f ${ANTICIPATE_PYTHON_SOURCES})
  configure_file(anticipate/${f} ${CMAKE_CURRENT_BINARY_DIR}/anticipate/${f} COPYONLY)
endforeach()

# Debian's interpreter looks in /usr/local/lib/python3.X/dist-packages; other prefixes
# need PYTHONPATH (docs/python.md).
set(ANTICIPATE_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where `cmake --install` puts the anticipate package, relative to the prefix")
install(TARGETS _anticipate LIBRARY DESTINATION ${ANTICIPATE_PYTHON_INSTALL_DIR}/anticipate COMPONENT python)
list(TRANSFORM ANTICIPATE_PYTHON_SOURCES PREPEND anticipate/)
install(FILES ${ANTICIPATE_PYTHON_SOURCES} DESTINATION ${ANTICIPATE_PYTHON_INSTALL_DIR}/anticipate COMPONENT python)

if(ANTICIPATE_BUILD_TESTS)
  # The pytest suite (python/tests) against the build tree; the CLI for the trace-hash check.
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};ANTICIPATE_BINARY=$<TARGET_FILE:anticipate>;ANTICIPATE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 600)
endif()

if(ANTICIPATE_BUILD_TESTS)
  # `cmake --install --component python` into a scratch prefix; the package imports
  # from there alone (another folder, no build tree on PYTHONPATH).
  set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/install-test)
  add_test(NAME python_install
           COMMAND sh -c "rm -rf \"$1\" && \"$2\" --install \"$3\" --component python --prefix \"$1\" > /dev/null && cd / && PYTHONPATH=\"$1/$4\" \"$5\" -c 'import sys, anticipate; assert anticipate.__file__.startswith(sys.argv[1]), anticipate.__file__; env = anticipate.Env(\"paper_arm2dof\"); env.reset(seed=1); env.step([0, 0, 0]); print(anticipate.__file__)' \"$1\""
                   sh ${_prefix} ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${ANTICIPATE_PYTHON_INSTALL_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(python_install PROPERTIES TIMEOUT 120)
endif()
