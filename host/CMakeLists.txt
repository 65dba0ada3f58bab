# The facedrive command line.
add_executable(facedrive
  cli/main.cpp
  cli/cmd_animate.cpp
  cli/cmd_demo.cpp
  cli/cmd_eval.cpp
  cli/cmd_geodesics.cpp
  cli/cmd_info.cpp
  cli/deformation_options.cpp
)
target_link_libraries(facedrive PRIVATE fd::engine CLI11::CLI11)
target_include_directories(facedrive PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(facedrive PRIVATE -Wall -Wextra)
