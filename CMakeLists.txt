cmake_minimum_required(VERSION 3.25)
project(softgrasp VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Grasp analysis with deformable fingers")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SOFTGRASP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SOFTGRASP_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(SOFTGRASP_WERROR "Treat warnings as errors" OFF)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(Qhull REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)

# Warnings for our own targets only.
add_library(softgrasp_warnings INTERFACE)
target_compile_options(softgrasp_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${SOFTGRASP_WERROR}>:-Werror>)

add_subdirectory(src/softgrasp)
# File formats with third-party parsers (assimp, urdfdom, tinyxml2, Coin3D, JSON scenes) live in
# softgrasp_io on top of the core, so the core's headers and link line stay small.
if(EXISTS ${PROJECT_SOURCE_DIR}/src/softgrasp_io/CMakeLists.txt)
  add_subdirectory(src/softgrasp_io)
endif()
# The studies (contact study, thumb experiment, paper reproduction) as library calls, on top of
# both: what the CLI commands and the Python module compute (src/softgrasp_studies/).
# The shared data beside the repository (GraspIt! models): the reproduction's default for the
# GraspIt! pad, and the importer tests' (which skip without it).
set(SOFTGRASP_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "folder holding graspit-models/ (GraspIt! hand and object files)")
add_subdirectory(src/softgrasp_studies)
add_subdirectory(apps/softgrasp)
option(SOFTGRASP_BUILD_PYTHON "Build the Python module (pybind11, /usr/bin/python3)" ON)
if(SOFTGRASP_BUILD_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

if(SOFTGRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  add_subdirectory(tests)
  if(EXISTS ${PROJECT_SOURCE_DIR}/web/CMakeLists.txt)
    add_subdirectory(web)  # the viewer's bundle check, JS unit tests and browser tests
  endif()
endif()
if(SOFTGRASP_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
  add_subdirectory(bench)
endif()
