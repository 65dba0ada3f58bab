# What facedrive's programs (CLI, benchmarks, tests, fuzzers) share beyond the library:
# the built-in demo face and performance, procedural meshes and blendshapes, fidelity measures against
# dense truth, process-wide allocator tuning, and the front ends' names of the library's options.
# Not part of the installed package.
add_library(facedrive_toolkit STATIC
  src/allocator_tuning.cpp
  src/demo_basis.cpp
  src/demo_face.cpp
  src/fidelity.cpp
  src/leave_one_out.cpp
  src/motion_difference.cpp
  src/option_words.cpp
  src/peak_memory.cpp
  src/procedural_mesh.cpp
)
add_library(facedrive::toolkit ALIAS facedrive_toolkit)
target_include_directories(facedrive_toolkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(facedrive_toolkit PUBLIC facedrive::engine)
target_compile_options(facedrive_toolkit PRIVATE -Wall -Wextra)
