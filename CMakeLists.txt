cmake_minimum_required(VERSION 3.20)
# The version is set here and nowhere else: version.h, `facedrive --version` and the
# package's facedriveConfigVersion.cmake all come from it.
project(facedrive VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)

# Tools and tests default on only when facedrive is the top-level project: an engine that
# add_subdirectory()s it gets the libraries alone.
option(FACEDRIVE_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(FACEDRIVE_BUILD_TOOLS "Build the facedrive command line and the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(FACEDRIVE_BUILD_FUZZERS "Build the libFuzzer harnesses (clang; scripts/fuzz.sh)" OFF)
option(FACEDRIVE_BUILD_PYTHON "Build the Python module (pybind11; host/python)" ${PROJECT_IS_TOP_LEVEL})
option(FACEDRIVE_BUILD_C "Build the C interface, libfacedrive.so (facedrive.h; host/c)" ON)
option(FACEDRIVE_BUILD_QT "Build facedrive-qt where Qt 6 Quick is found (host/qt; with the tools)" ON)
option(FACEDRIVE_USE_CHOLMOD "Use SuiteSparse CHOLMOD instead of Eigen for sparse factorisations (measured slower here)" OFF)

if(FACEDRIVE_BUILD_PYTHON OR FACEDRIVE_BUILD_C)
  # The Python module and the C interface link the static libraries into shared objects.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
if(FACEDRIVE_BUILD_PYTHON)
  # Debian's python3 (the one Blender embeds) unless told otherwise: the first python3 on
  # a PATH may be another.
  set(PYBIND11_FINDPYTHON ON)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(nanoflann 1.4 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED)
# glTF reading: Debian's tinygltf (a shared library) and meshoptimizer (EXT_meshopt_compression).
find_package(TinyGLTF REQUIRED)
find_package(meshoptimizer REQUIRED)

add_subdirectory(engine)
add_subdirectory(shaders)
add_subdirectory(host)
if(FACEDRIVE_BUILD_TOOLS)
  add_subdirectory(bench)
endif()
if(FACEDRIVE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(FACEDRIVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The CMake package: find_package(facedrive 0.2) gives facedrive::runtime, facedrive::engine,
# facedrive::vulkan and facedrive::c.
include(CMakePackageConfigHelpers)
set(FACEDRIVE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/facedrive)
install(EXPORT facedriveTargets NAMESPACE facedrive:: DESTINATION ${FACEDRIVE_CMAKE_DIR})
if(FACEDRIVE_BUILD_C)
  install(EXPORT facedriveCTargets NAMESPACE facedrive:: DESTINATION ${FACEDRIVE_CMAKE_DIR})
endif()
configure_package_config_file(cmake/facedriveConfig.cmake.in ${PROJECT_BINARY_DIR}/facedriveConfig.cmake
  INSTALL_DESTINATION ${FACEDRIVE_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/facedriveConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/facedriveConfig.cmake ${PROJECT_BINARY_DIR}/facedriveConfigVersion.cmake
  DESTINATION ${FACEDRIVE_CMAKE_DIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/facedrive)
