cmake_minimum_required(VERSION 3.20)
project(facedrive VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FACEDRIVE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FACEDRIVE_USE_CHOLMOD "Use SuiteSparse CHOLMOD instead of Eigen for sparse factorisations (measured slower here)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

add_subdirectory(engine)
add_subdirectory(shaders)
add_subdirectory(host)
add_subdirectory(bench)

if(FACEDRIVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
