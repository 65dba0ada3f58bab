find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(facedrive_engine_tests
  analytic_distances.cpp
  biharmonic_weights_test.cpp
  capture_to_features_test.cpp
  cpu_evaluator_test.cpp
  fuzz_regressions_test.cpp
  heat_geodesics_test.cpp
  marching_geodesics_test.cpp
  marker_filters_test.cpp
  mocap_c3d_test.cpp
  mesh_check_test.cpp
  mocap_csv_test.cpp
  mocap_trc_test.cpp
  obj_reader_test.cpp
  pbw_weights_test.cpp
  point_cache_test.cpp
  rbf_system_test.cpp
  retarget_test.cpp
  rig_file_test.cpp
  rig_fitting_test.cpp
  rig_test.cpp
  rigid_alignment_test.cpp
  test_rigs.cpp
  vertex_normals_test.cpp
)
target_include_directories(facedrive_engine_tests PRIVATE ${PROJECT_SOURCE_DIR})
# Real sample files beside the clone; their tests skip where the folder is absent.
target_compile_definitions(facedrive_engine_tests PRIVATE FACEDRIVE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
                                                     FACEDRIVE_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions")
target_link_libraries(facedrive_engine_tests PRIVATE fd::engine GTest::gtest GTest::gtest_main)
gtest_discover_tests(facedrive_engine_tests DISCOVERY_TIMEOUT 60)

# Command-line tests run the real binary.
if(TARGET facedrive)
add_executable(facedrive_cli_tests
  cli_animate_test.cpp
  cli_bad_input_test.cpp
  cli_geodesics_test.cpp
  cli_render_test.cpp
  cli_runner.cpp
)
target_include_directories(facedrive_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(facedrive_cli_tests PRIVATE FACEDRIVE_CLI_PATH="$<TARGET_FILE:facedrive>")
find_package(PNG REQUIRED)
target_link_libraries(facedrive_cli_tests PRIVATE fd::engine GTest::gtest GTest::gtest_main PNG::PNG)
add_dependencies(facedrive_cli_tests facedrive)
gtest_discover_tests(facedrive_cli_tests DISCOVERY_TIMEOUT 60)
endif()

# Vulkan tests: one device for the binary, validation layer on (lavapipe in CI).
add_executable(facedrive_vulkan_tests
  gpu_failure_test.cpp
  gpu_rig_test.cpp
  preview_renderer_test.cpp
  test_rigs.cpp
  vulkan_environment.cpp
)
target_include_directories(facedrive_vulkan_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(facedrive_vulkan_tests PRIVATE fd::vulkan_standalone fd::shaders GTest::gtest GTest::gtest_main)
target_compile_options(facedrive_vulkan_tests PRIVATE -Wno-missing-field-initializers)
# One process for the whole binary: the device is shared, as in a renderer.
add_test(NAME facedrive_vulkan_tests COMMAND facedrive_vulkan_tests)

# Every SPIR-V module passes spirv-val.
find_program(SPIRV_VAL spirv-val REQUIRED)
foreach(spv ${FACEDRIVE_SPIRV_FILES})
  get_filename_component(name ${spv} NAME_WE)
  add_test(NAME spirv_val_${name} COMMAND ${SPIRV_VAL} --target-env vulkan1.1 ${spv})
endforeach()

# The README's embed snippet, compiled and run in a downstream project that pulls
# facedrive in with add_subdirectory (a clean configure and build of its own).
add_test(NAME downstream_embed
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/downstream ${CMAKE_CURRENT_BINARY_DIR}/downstream
          --build-generator ${CMAKE_GENERATOR}
          --build-options -DFACEDRIVE_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release
          --test-command downstream_embed)
set_tests_properties(downstream_embed PROPERTIES ENVIRONMENT "MAKEFLAGS=-j2" TIMEOUT 900)
