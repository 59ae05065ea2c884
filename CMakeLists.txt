cmake_minimum_required(VERSION 3.25)
project(anticipate VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ANTICIPATE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ANTICIPATE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ANTICIPATE_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(ANTICIPATE_FUZZ "Build the libFuzzer targets in fuzz/ (clang; scripts/fuzz.sh)" OFF)

# The Python module (python/, docs/python.md): on where pybind11 and Debian's
# interpreter are found. Not in the sanitizer build: an extension loaded into an
# uninstrumented interpreter would need the ASan runtime preloaded.
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)  # the python3 on PATH may be a pyenv shim without numpy
endif()
set(ANTICIPATE_PYTHON_DEFAULT OFF)
if(NOT ANTICIPATE_SANITIZE)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.10 CONFIG QUIET)
    if(pybind11_FOUND)
      set(ANTICIPATE_PYTHON_DEFAULT ON)
    endif()
  endif()
endif()
option(ANTICIPATE_PYTHON "Build the Python module anticipate (pybind11)" ${ANTICIPATE_PYTHON_DEFAULT})
if(ANTICIPATE_PYTHON)
  if(ANTICIPATE_SANITIZE)
    message(FATAL_ERROR "ANTICIPATE_PYTHON needs a build without ANTICIPATE_SANITIZE")
  endif()
  # The libraries are linked into a shared extension module.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(ANTICIPATE_SANITIZE)
  # -O2, not Release's -O3: the instrumented build compiles about a quarter faster
  # (CI builds it from scratch), and without -ffast-math the arithmetic is the same.
  string(REPLACE "-O3" "-O2" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
  string(REPLACE "-O3" "-O2" CMAKE_C_FLAGS_RELEASE "${CMAKE_C_FLAGS_RELEASE}")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ANTICIPATE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ANTICIPATE_FUZZ needs clang (CC=clang CXX=clang++)")
  endif()
  # Coverage and sanitizers in every library; libFuzzer's main only in fuzz/ targets.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
# The MPI executor (experiment/mpi_executor.cpp) is optional: on by default where
# Open MPI is found, and the program works without it.
# The C API through the CXX component (the project enables no C compiler), without
# the MPI C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
set(MPI_DETERMINE_LIBRARY_VERSION TRUE)
find_package(MPI COMPONENTS CXX QUIET)
set(ANTICIPATE_MPI_DEFAULT OFF)
if(MPI_CXX_FOUND AND MPI_CXX_LIBRARY_VERSION_STRING MATCHES "Open MPI")
  set(ANTICIPATE_MPI_DEFAULT ON)
endif()
option(ANTICIPATE_MPI "Build the MPI executor (mpirun -np N anticipate bench ...)" ${ANTICIPATE_MPI_DEFAULT})
if(ANTICIPATE_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "ANTICIPATE_MPI is ON but no MPI was found (Debian: libopenmpi-dev openmpi-bin)")
endif()

# Includes are written from the repository root: #include "sim/polytope.h".
add_subdirectory(sim)
add_subdirectory(learning)
add_subdirectory(scenes)
add_subdirectory(render)
add_subdirectory(experiment)
add_subdirectory(app)

if(ANTICIPATE_BUILD_BENCH AND NOT ANTICIPATE_SANITIZE)
  add_subdirectory(bench)
endif()

if(ANTICIPATE_FUZZ)
  add_subdirectory(fuzz)
endif()

if(ANTICIPATE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After enable_testing(): python/ adds the pytest suite to ctest.
if(ANTICIPATE_PYTHON)
  add_subdirectory(python)
endif()
