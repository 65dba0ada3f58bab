# fd::engine: CPU-only precompute and evaluation (Eigen, no Vulkan headers).
add_library(facedrive_engine STATIC
  allocator_tuning.cpp
  animation.cpp
  biharmonic_weights.cpp
  atomic_file.cpp
  capture_to_features.cpp
  cotan_operators.cpp
  cpu_evaluator.cpp
  demo_face.cpp
  fidelity.cpp
  file_reading.cpp
  frame_params.cpp
  geodesics.cpp
  gap_filling.cpp
  heat_geodesics.cpp
  marching_geodesics.cpp
  marker_filters.cpp
  marker_set.cpp
  mesh.cpp
  mesh_check.cpp
  mocap_c3d.cpp
  mocap_csv.cpp
  mocap_reader.cpp
  mocap_trc.cpp
  obj_reader.cpp
  obj_sequence.cpp
  pbw_weights.cpp
  point_cache.cpp
  procedural_mesh.cpp
  rbf_kernels.cpp
  rbf_system.cpp
  retarget.cpp
  rig.cpp
  rigid_alignment.cpp
  rig_file.cpp
  rig_fitting.cpp
  sparse_cholesky.cpp
  text_parse.cpp
  vertex_normals.cpp
)
add_library(fd::engine ALIAS facedrive_engine)
target_include_directories(facedrive_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(facedrive_engine PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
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
