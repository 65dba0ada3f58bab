# facedrive::engine: the CPU library (Eigen, no Vulkan). Public headers live in
# include/facedrive/<area>/, sources in src/<area>/, one folder per area:
#   core       results and errors, text parsing and quoting, whole-file and atomic I/O
#   numerics   sparse Cholesky, dense subset solves, rigid and similarity alignment, nearest-point index
#   mesh       the mesh, OBJ reader, checks, seams, normals, cotan operators
#   geodesics  marching (exact unfolding) and heat-method distances
#   deform     PBW, RBF systems, biharmonic weights, the rig precompute and its runtime, frame solve, CPU evaluator
#   capture    capture readers, gaps, filters, stabilisation, retargeting, rig fitting
#   io         point caches, rig files, baked rigs, OBJ frames, glTF, whole-animation writing
add_library(facedrive_engine STATIC
  src/core/atomic_file.cpp
  src/core/file_reading.cpp
  src/core/quoted_text.cpp
  src/core/text_parse.cpp
  src/numerics/point_index.cpp
  src/numerics/rigid_alignment.cpp
  src/numerics/sparse_cholesky.cpp
  src/numerics/subset_solver.cpp
  src/mesh/cotan_operators.cpp
  src/mesh/mesh.cpp
  src/mesh/mesh_check.cpp
  src/mesh/obj_reader.cpp
  src/mesh/seams.cpp
  src/mesh/vertex_normals.cpp
  src/geodesics/geodesics.cpp
  src/geodesics/heat_geodesics.cpp
  src/geodesics/marching_geodesics.cpp
  src/deform/biharmonic_weights.cpp
  src/deform/cpu_evaluator.cpp
  src/deform/frame_params.cpp
  src/deform/pbw_weights.cpp
  src/deform/rbf_kernels.cpp
  src/deform/rbf_system.cpp
  src/deform/rig.cpp
  src/deform/rig_runtime.cpp
  src/deform/rig_tables.cpp
  src/capture/capture_stream.cpp
  src/capture/capture_to_features.cpp
  src/capture/gap_filling.cpp
  src/capture/marker_filters.cpp
  src/capture/marker_set.cpp
  src/capture/mocap_c3d.cpp
  src/capture/one_euro_filter.cpp
  src/capture/mocap_csv.cpp
  src/capture/mocap_reader.cpp
  src/capture/mocap_trc.cpp
  src/capture/plausibility.cpp
  src/capture/retarget.cpp
  src/capture/rig_fitting.cpp
  src/capture/rigid_markers.cpp
  src/io/animation.cpp
  src/io/baked_rig.cpp
  src/io/gltf_export.cpp
  src/io/mdd_cache.cpp
  src/io/morph_targets.cpp
  src/io/obj_sequence.cpp
  src/io/point_cache.cpp
  src/io/rig_file.cpp
  src/io/rig_loading.cpp
)
add_library(facedrive::engine ALIAS facedrive_engine)
set_target_properties(facedrive_engine PROPERTIES EXPORT_NAME engine OUTPUT_NAME facedrive_engine)

# The version, from the one place it is set (the project() call), as a header.
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/include/facedrive/version.h @ONLY)

target_include_directories(facedrive_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)  # the engine's private headers (src/core/simd_clones.h)
# nlohmann_json and nanoflann are header-only and used inside the sources alone: not part
# of the package's interface.
target_link_libraries(facedrive_engine PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:nanoflann::nanoflann> OpenMP::OpenMP_CXX ZLIB::ZLIB)
# -fno-math-errno lets sqrt vectorise (facedrive never reads errno).
target_compile_options(facedrive_engine PRIVATE -Wall -Wextra -fno-math-errno)

if(FACEDRIVE_USE_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
  if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY AND SUITESPARSECONFIG_LIBRARY)
    message(STATUS "facedrive: sparse factorisation with CHOLMOD (${CHOLMOD_LIBRARY})")
    target_include_directories(facedrive_engine PRIVATE ${CHOLMOD_INCLUDE_DIR})
    target_link_libraries(facedrive_engine PRIVATE ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
    target_compile_definitions(facedrive_engine PRIVATE FACEDRIVE_HAVE_CHOLMOD=1)
  else()
    message(STATUS "facedrive: CHOLMOD not found, using Eigen's SimplicialLDLT")
  endif()
endif()

install(TARGETS facedrive_engine EXPORT facedriveTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/facedrive DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/generated/include/facedrive/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/facedrive)
