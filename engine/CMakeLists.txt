# The CPU libraries (Eigen, no Vulkan), in two: facedrive::runtime (runtime/: what runs
# every frame) and facedrive::engine above it (the precompute, capture processing, file
# formats). Public headers live in include/facedrive/<area>/, sources in src/<area>/:
#   runtime/   core (results, text, file I/O, units) and runtime (the rig's runtime)
#   numerics   sparse Cholesky, rigid and similarity alignment, nearest-point index
#   mesh       OBJ reader, checks, seams, topology, cotan operators
#   geodesics  marching (exact unfolding) and heat-method distances
#   precompute PBW, RBF systems, biharmonic weights, the rig precompute that makes a runtime
#   capture    capture readers, gaps, filters, stabilisation, retargeting, rig fitting
#   io         point caches, rig files, OBJ frames, glTF, whole-animation writing
add_subdirectory(runtime)

add_library(facedrive_engine STATIC
  src/numerics/point_index.cpp
  src/numerics/point_matching.cpp
  src/numerics/rigid_alignment.cpp
  src/numerics/sparse_cholesky.cpp
  src/mesh/cotan_operators.cpp
  src/mesh/mesh_check.cpp
  src/mesh/mesh_simplification.cpp
  src/mesh/mesh_topology.cpp
  src/mesh/obj_reader.cpp
  src/mesh/prolongation.cpp
  src/mesh/seams.cpp
  src/mesh/surface_query.cpp
  src/geodesics/geodesics.cpp
  src/geodesics/heat_geodesics.cpp
  src/geodesics/marching_geodesics.cpp
  src/precompute/biharmonic_weights.cpp
  src/precompute/deformation_transfer.cpp
  src/precompute/blendshape_rig.cpp
  src/precompute/coarse_level.cpp
  src/precompute/pbw_weights.cpp
  src/precompute/rbf_system.cpp
  src/precompute/rig.cpp
  src/precompute/template_registration.cpp
  src/capture/blend_strength.cpp
  src/capture/capture_plan.cpp
  src/capture/capture_stream.cpp
  src/capture/capture_to_features.cpp
  src/capture/gap_filling.cpp
  src/capture/landmark_lifting.cpp
  src/capture/landmark_track.cpp
  src/capture/live_capture.cpp
  src/capture/live_marker_cleaner.cpp
  src/capture/marker_cleaning.cpp
  src/capture/marker_filters.cpp
  src/capture/marker_neighbours.cpp
  src/capture/marker_set.cpp
  src/capture/mocap_c3d.cpp
  src/capture/mocap_csv.cpp
  src/capture/mocap_reader.cpp
  src/capture/mocap_trc.cpp
  src/capture/one_euro_filter.cpp
  src/capture/pinhole_camera.cpp
  src/capture/plausibility.cpp
  src/capture/retarget.cpp
  src/capture/rig_fitting.cpp
  src/capture/rigid_markers.cpp
  src/io/animation.cpp
  src/io/basis_transfer.cpp
  src/io/blendshape_files.cpp
  src/io/gltf_export.cpp
  src/io/gltf_mesh.cpp
  src/io/gltf_preparation.cpp
  src/io/mdd_cache.cpp
  src/io/mesh_file.cpp
  src/io/morph_targets.cpp
  src/io/obj_sequence.cpp
  src/io/point_cache.cpp
  src/io/point_cache_recording.cpp
  src/io/precompute_settings.cpp
  src/io/rig_file.cpp
  src/io/rig_baking.cpp
  src/io/rig_loading.cpp
  src/io/rig_making.cpp
  src/io/weight_tracks.cpp
)
add_library(facedrive::engine ALIAS facedrive_engine)
set_target_properties(facedrive_engine PROPERTIES EXPORT_NAME engine OUTPUT_NAME facedrive_engine)

target_include_directories(facedrive_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# nlohmann_json and nanoflann are header-only and used inside the sources alone: not part
# of the package's interface.
target_link_libraries(facedrive_engine PUBLIC facedrive::runtime
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:nanoflann::nanoflann> OpenMP::OpenMP_CXX ZLIB::ZLIB
          TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer)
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
