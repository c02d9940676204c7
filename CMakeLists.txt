cmake_minimum_required(VERSION 3.22)
project(swarmform VERSION 0.1.0 LANGUAGES CXX)

# One library target per folder, namespaced swarmform::<folder>; apps/ builds the CLI.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # plugins link against the static libraries' symbols
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWARMFORM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SWARMFORM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SWARMFORM_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(SWARMFORM_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SWARMFORM_WITH_OMPL "Build the OMPL planner adapters (planners/ompl/)" ON)
option(SWARMFORM_UNITY_BUILD "Compile each library folder in a few large translation units" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(SWARMFORM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The version string recorded in every output.
add_compile_definitions(SWARMFORM_VERSION="${PROJECT_VERSION}")

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
if(SWARMFORM_WITH_OMPL)
  find_package(ompl REQUIRED)            # lower-case; sets OMPL_INCLUDE_DIRS / OMPL_LIBRARIES
  find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
endif()
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# The bench sweep over MPI (benchmark/sweep_mpi.cpp, the only file that includes mpi.h): on by default
# when an MPI with C++ support is found (Debian: libopenmpi-dev). Off, `bench --mpi` says so.
if(NOT DEFINED SWARMFORM_WITH_MPI OR SWARMFORM_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
option(SWARMFORM_WITH_MPI "Build the MPI bench sweep (needs MPI; default ON when found)" ${MPI_CXX_FOUND})
if(SWARMFORM_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(WARNING "SWARMFORM_WITH_MPI: no MPI (C++) found; building without the MPI sweep")
  set(SWARMFORM_WITH_MPI OFF)
endif()

# Headers are included as "collision/world.h", "planners/planner.h", ... from the repository root.
set(SWARMFORM_INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

# The layers, bottom up: apps -> benchmark -> report -> sim -> {formation, planners} -> collision -> core
# (scripts/check_layers.py enforces the direction; docs/architecture.md explains it).
add_subdirectory(core)
add_subdirectory(collision)
add_subdirectory(planners)
# Planner libraries beyond the core: linked by the executables, which register them at start-up.
set(SWARMFORM_PLANNER_LIBS "")
set(SWARMFORM_PLANNER_STARTUP "")
if(SWARMFORM_WITH_OMPL)
  add_subdirectory(planners/ompl)
  set(SWARMFORM_PLANNER_LIBS swarmform_planners_ompl)
  set(SWARMFORM_PLANNER_STARTUP swarmform_planners_ompl_startup)
endif()
add_subdirectory(formation)
add_subdirectory(sim)
add_subdirectory(report)
add_subdirectory(benchmark)
add_subdirectory(apps)
# The header-only libraries (CLI11, nlohmann/json, yaml-cpp, OMPL, Eigen) cost most of each file's
# compile time, mainly in code generated again for every file that includes them; compiling a
# folder's files together pays that once per batch. Tests stay one file per unit.
if(SWARMFORM_UNITY_BUILD)
  set(SWARMFORM_LIBRARY_TARGETS swarmform_core swarmform_collision swarmform_planners swarmform_formation
      swarmform_sim swarmform_report swarmform_benchmark swarmform)
  if(SWARMFORM_WITH_OMPL)
    list(APPEND SWARMFORM_LIBRARY_TARGETS swarmform_planners_ompl)
  endif()
  set_target_properties(${SWARMFORM_LIBRARY_TARGETS} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  # FCL's worlds (2D and 3D) are heavy files on their own, and their private types may not share a unit.
  set_source_files_properties(collision/world.cpp collision/solid_world.cpp TARGET_DIRECTORY swarmform_collision
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
add_subdirectory(examples)
include(cmake/install.cmake)

# The Python API (python/): a pybind11 module over the libraries, a layer above apps/. Built for
# Debian's /usr/bin/python3 (where python3-numpy, python3-pandas and pybind11-dev live) unless
# Python_EXECUTABLE says otherwise; off when pybind11 is missing.
option(SWARMFORM_WITH_PYTHON "Build the Python module (python/; needs pybind11-dev)" ON)
if(SWARMFORM_WITH_PYTHON AND SWARMFORM_SANITIZE)
  # An AddressSanitizer module cannot load into a Python that was not started with the ASan runtime.
  message(STATUS "swarmform: the Python module is not built with SWARMFORM_SANITIZE")
  set(SWARMFORM_WITH_PYTHON OFF)
endif()
if(SWARMFORM_WITH_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python COMPONENTS Interpreter Development.Module QUIET)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND Python_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "swarmform: no pybind11 or Python development files; the Python module is not built")
    set(SWARMFORM_WITH_PYTHON OFF)
  endif()
endif()

if(SWARMFORM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(SWARMFORM_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(perf)
  endif()
endif()

if(SWARMFORM_FUZZ)
  add_subdirectory(fuzz)
endif()
