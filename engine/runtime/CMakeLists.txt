# facedrive::runtime: what runs every frame, and all an embedder of baked rigs links. The
# mesh, its normals, the rig's runtime and tables, the frame solve, the CPU evaluator and
# baked-rig files, over core (results and errors, text, file I/O, units). Eigen Core in
# its interface, nothing of the precompute (facedrive::engine lies above it).
add_library(facedrive_runtime STATIC
  src/core/atomic_file.cpp
  src/core/file_reading.cpp
  src/core/quoted_text.cpp
  src/core/text_parse.cpp
  src/core/units.cpp
  src/runtime/baked_rig.cpp
  src/runtime/blendshape_basis.cpp
  src/runtime/blendshape_solve.cpp
  src/runtime/cpu_evaluator.cpp
  src/runtime/frame_params.cpp
  src/runtime/rbf_kernels.cpp
  src/runtime/rig_runtime.cpp
  src/runtime/rig_tables.cpp
  src/runtime/subset_solver.cpp
  src/runtime/vertex_normals.cpp
)
# The version, from the one place it is set (the project() call), as a header.
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/include/facedrive/version.h @ONLY)
add_library(facedrive::runtime ALIAS facedrive_runtime)
set_target_properties(facedrive_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME facedrive_runtime)
target_include_directories(facedrive_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)  # private headers (src/core/simd_clones.h)
target_link_libraries(facedrive_runtime PUBLIC Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX ZLIB::ZLIB)
# -fno-math-errno lets sqrt vectorise (facedrive never reads errno). -ffp-contract=off: the
# evaluator's arithmetic is the source's, in its order, on every processor (no FMA in the
# AVX2 and AVX-512 clones either), as the shaders do it (`precise`): the GPU equals the CPU.
target_compile_options(facedrive_runtime PRIVATE -Wall -Wextra -fno-math-errno -ffp-contract=off)

install(TARGETS facedrive_runtime EXPORT facedriveTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/facedrive DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/generated/include/facedrive/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/facedrive)
