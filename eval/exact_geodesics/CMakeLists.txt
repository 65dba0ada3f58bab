# Accuracy of facedrive's heat-method geodesics against exact polyhedral geodesics
# (CGAL's Surface_mesh_shortest_path, Xin-Wang). A separate program on purpose: CGAL is
# GPL, so it is kept out of the library, its tests and the main build (README.md here).
#   cmake -S eval/exact_geodesics -B build-eval && cmake --build build-eval
#   build-eval/exact_geodesics_check MESH.obj [sources]
cmake_minimum_required(VERSION 3.20)
project(facedrive_exact_geodesics LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(CGAL REQUIRED)
# facedrive's libraries alone (tools and tests default off under add_subdirectory).
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. ${CMAKE_BINARY_DIR}/facedrive)
add_executable(exact_geodesics_check exact_geodesics_check.cpp)
target_link_libraries(exact_geodesics_check PRIVATE facedrive::engine CGAL::CGAL)
