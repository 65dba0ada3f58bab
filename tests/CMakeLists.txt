# Tests mirror the layout: engine/<area>/ for facedrive::engine, vulkan/ for the embeddable
# runtime, preview/ for the renderer, window/ for the live window, cli/ for the binary end to end, package/ for the
# installed CMake package, layout/ for the include graph; support/ holds shared helpers.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(facedrive_test_support STATIC
  support/analytic_distances.cpp
  support/lab_capture.cpp
  support/test_rigs.cpp
)
target_include_directories(facedrive_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facedrive_test_support PUBLIC facedrive::engine facedrive::toolkit GTest::gtest)

add_executable(facedrive_engine_tests
  engine/fuzz_regressions_test.cpp
  engine/runtime/baked_rig_test.cpp
  engine/runtime/blendshape_solve_test.cpp
  engine/runtime/cpu_evaluator_test.cpp
  engine/runtime/subset_cache_test.cpp
  engine/runtime/vertex_normals_test.cpp
  engine/runtime/core/atomic_folder_test.cpp
  engine/runtime/core/quoted_text_test.cpp
  engine/capture/blend_strength_test.cpp
  engine/capture/capture_stream_test.cpp
  engine/capture/capture_to_features_test.cpp
  engine/capture/landmark_lifting_test.cpp
  engine/capture/landmark_track_test.cpp
  engine/capture/marker_cleaning_test.cpp
  engine/capture/marker_filters_test.cpp
  engine/capture/mocap_c3d_test.cpp
  engine/capture/one_euro_filter_test.cpp
  engine/capture/mocap_csv_test.cpp
  engine/capture/mocap_trc_test.cpp
  engine/capture/retarget_test.cpp
  engine/capture/rig_fitting_test.cpp
  engine/capture/rigid_markers_test.cpp
  engine/precompute/biharmonic_weights_test.cpp
  engine/precompute/multilevel_test.cpp
  engine/precompute/blendshape_rig_test.cpp
  engine/precompute/pbw_weights_test.cpp
  engine/precompute/rbf_system_test.cpp
  engine/precompute/rig_test.cpp
  engine/geodesics/heat_geodesics_test.cpp
  engine/geodesics/marching_geodesics_test.cpp
  engine/io/basis_transfer_test.cpp
  engine/io/blendshape_files_test.cpp
  engine/io/gltf_export_test.cpp
  engine/io/gltf_mesh_test.cpp
  engine/io/mdd_cache_test.cpp
  engine/io/point_cache_recording_test.cpp
  engine/io/point_cache_test.cpp
  engine/io/rig_file_test.cpp
  engine/mesh/mesh_check_test.cpp
  engine/mesh/mesh_simplification_test.cpp
  engine/mesh/obj_reader_test.cpp
  engine/mesh/prolongation_test.cpp
  engine/mesh/seams_test.cpp
  engine/numerics/rigid_alignment_test.cpp
)
# Real sample files beside the clone; their tests skip where the folder is absent.
target_compile_definitions(facedrive_engine_tests PRIVATE FACEDRIVE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
                                                     FACEDRIVE_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions")
target_link_libraries(facedrive_engine_tests PRIVATE facedrive_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(facedrive_engine_tests DISCOVERY_TIMEOUT 60)

# Command-line tests run the real binary.
if(TARGET facedrive)
  find_package(PNG REQUIRED)
  add_executable(facedrive_cli_tests
    cli/cli_animate_test.cpp
    cli/cli_cleaning_test.cpp
    cli/cli_bake_test.cpp
    cli/cli_progress_test.cpp
    cli/cli_blender_test.cpp
    cli/cli_blendshapes_test.cpp
    cli/cli_bad_input_test.cpp
    cli/cli_export_test.cpp
    cli/cli_geodesics_test.cpp
    cli/cli_live_test.cpp
    cli/cli_new_user_test.cpp
    cli/cli_render_test.cpp
    cli/cli_transfer_test.cpp
    cli/cli_video_test.cpp
    cli/cli_runner.cpp
    cli/cli_view_test.cpp
    cli/png_file.cpp
    live/osc_frames_test.cpp
    live/osc_weights_test.cpp
  )
  # A Vulkan layer that loses the device after N submits, in the loader's chain of a whole
  # process (VK_LAYER_PATH names its folder, VK_INSTANCE_LAYERS enables it).
  add_library(facedrive_lose_device_layer MODULE support/lose_device_layer.cpp)
  target_link_libraries(facedrive_lose_device_layer PRIVATE Vulkan::Headers)
  set_target_properties(facedrive_lose_device_layer PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/layers)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layers/VkLayer_facedrive_lose_device.json CONTENT
"{\"file_format_version\": \"1.1.2\", \"layer\": {\"name\": \"VK_LAYER_FACEDRIVE_lose_device\", \"type\": \"GLOBAL\",
 \"library_path\": \"$<TARGET_FILE:facedrive_lose_device_layer>\", \"api_version\": \"1.3.0\", \"implementation_version\": \"1\",
 \"description\": \"facedrive's tests: VK_ERROR_DEVICE_LOST after FACEDRIVE_LOSE_DEVICE_AFTER_SUBMITS queue submits\"}}
")
  target_compile_definitions(facedrive_cli_tests PRIVATE FACEDRIVE_CLI_PATH="$<TARGET_FILE:facedrive>"
                                                    FACEDRIVE_LAYER_DIR="${CMAKE_CURRENT_BINARY_DIR}/layers"
                                                    FACEDRIVE_VERSION_TEXT="${PROJECT_VERSION}"
                                                    FACEDRIVE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
                                                    FACEDRIVE_GLTF_VALIDATOR="${CMAKE_CURRENT_SOURCE_DIR}/gltf/validate.mjs"
                                                    FACEDRIVE_BLENDER_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/blender/import_glb.py")
  target_link_libraries(facedrive_cli_tests PRIVATE facedrive_test_support facedrive::live GTest::gtest_main PNG::PNG nlohmann_json::nlohmann_json)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBLO_TESTS REQUIRED IMPORTED_TARGET liblo)  # the tests build bad bundles with it
  target_link_libraries(facedrive_cli_tests PRIVATE PkgConfig::LIBLO_TESTS)
  add_dependencies(facedrive_cli_tests facedrive facedrive_lose_device_layer)
  gtest_discover_tests(facedrive_cli_tests DISCOVERY_TIMEOUT 60)
endif()

# The Python module (host/python): pytest over the build tree's package, compared with the
# command line; the README's example among them.
if(TARGET _facedrive AND TARGET facedrive)
  set(python_test_environment
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FACEDRIVE_CLI=$<TARGET_FILE:facedrive>;FACEDRIVE_README=${PROJECT_SOURCE_DIR}/README.md;FACEDRIVE_BUILD_DIR=${PROJECT_BINARY_DIR};MPLBACKEND=Agg")
  add_test(NAME python_module COMMAND ${FACEDRIVE_PYTHON} -m pytest -q -p no:cacheprovider --ignore=${CMAKE_CURRENT_SOURCE_DIR}/python/test_batch.py
                                      ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES TIMEOUT 300 ENVIRONMENT "${python_test_environment}")
  # Batches on a Dask LocalCluster (worker processes), beside the module's other tests.
  add_test(NAME python_batch COMMAND ${FACEDRIVE_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_batch.py)
  set_tests_properties(python_batch PROPERTIES TIMEOUT 180 ENVIRONMENT "${python_test_environment}")
endif()

# facedrive inside Qt Quick's Vulkan frame (host/qt), under Xvfb with the validation layer.
if(TARGET facedrive_qt AND TARGET facedrive AND FACEDRIVE_PYTHON)
  add_test(NAME qt_host COMMAND ${FACEDRIVE_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/qt)
  set_tests_properties(qt_host PROPERTIES TIMEOUT 300 ENVIRONMENT "FACEDRIVE_CLI=$<TARGET_FILE:facedrive>;FACEDRIVE_QT=$<TARGET_FILE:facedrive_qt>;MPLBACKEND=Agg")
endif()

# Vulkan tests: one device for the binary, validation layer on (lavapipe in CI).
add_executable(facedrive_vulkan_tests
  vulkan/device_clock_test.cpp
  vulkan/gpu_batch_test.cpp
  vulkan/gpu_failure_test.cpp
  vulkan/gpu_rig_test.cpp
  preview/preview_renderer_test.cpp
  support/vulkan_environment.cpp
  support/gpu_checks.cpp
)
target_link_libraries(facedrive_vulkan_tests PRIVATE facedrive_test_support facedrive::standalone facedrive::preview
                                                     facedrive_shader_headers GTest::gtest_main)
target_compile_options(facedrive_vulkan_tests PRIVATE -Wno-missing-field-initializers)
target_compile_definitions(facedrive_vulkan_tests PRIVATE FACEDRIVE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
# One process for the whole binary: the device is shared, as in a renderer.
add_test(NAME facedrive_vulkan_tests COMMAND facedrive_vulkan_tests)

# The live path's allocation counts: malloc, calloc and realloc wrapped at link time
# (support/allocation_counter.h), in the two binaries that count.
set(allocation_counting -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
add_executable(facedrive_live_allocation_tests live/live_session_allocations_test.cpp support/allocation_counter.cpp)
target_link_libraries(facedrive_live_allocation_tests PRIVATE facedrive_test_support facedrive::live facedrive::standalone GTest::gtest_main)
target_link_options(facedrive_live_allocation_tests PRIVATE ${allocation_counting})
gtest_discover_tests(facedrive_live_allocation_tests DISCOVERY_TIMEOUT 60)

# The live window: a real display (Xvfb where xvfb-run is installed), a real swapchain.
add_executable(facedrive_window_tests window/face_window_test.cpp support/gpu_checks.cpp support/allocation_counter.cpp)
target_link_libraries(facedrive_window_tests PRIVATE facedrive_test_support facedrive::window GTest::gtest_main)
target_link_options(facedrive_window_tests PRIVATE ${allocation_counting})
target_compile_options(facedrive_window_tests PRIVATE -Wno-missing-field-initializers)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  # Its own range of display numbers: two xvfb-run -a starting at once may pick the same one.
  add_test(NAME facedrive_window_tests COMMAND ${XVFB_RUN} -a -n 137 -s "-screen 0 1024x768x24" $<TARGET_FILE:facedrive_window_tests>)
else()
  add_test(NAME facedrive_window_tests COMMAND facedrive_window_tests)  # skips without a display (fails under CI=true)
endif()

# Every SPIR-V module passes spirv-val.
find_program(SPIRV_VAL spirv-val REQUIRED)
foreach(spv ${FACEDRIVE_SPIRV_FILES})
  get_filename_component(name ${spv} NAME_WE)
  set(target_env vulkan1.1)
  if(name MATCHES "_batch")
    set(target_env vulkan1.2)  # buffer device addresses
  endif()
  add_test(NAME spirv_val_${name} COMMAND ${SPIRV_VAL} --target-env ${target_env} ${spv})
endforeach()

# Each installed header compiles on its own (one translation unit per header).
file(GLOB_RECURSE public_headers RELATIVE ${PROJECT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/engine/include/facedrive/*.h ${PROJECT_SOURCE_DIR}/engine/runtime/include/facedrive/*.h
  ${PROJECT_SOURCE_DIR}/host/vulkan/include/facedrive/*.h)
set(header_units)
foreach(header ${public_headers})
  string(REGEX REPLACE "^.*/include/" "" include_path ${header})
  string(MAKE_C_IDENTIFIER ${include_path} unit)
  set(unit_file ${CMAKE_CURRENT_BINARY_DIR}/header_units/${unit}.cpp)
  file(CONFIGURE OUTPUT ${unit_file} CONTENT "#include <${include_path}>\n")
  list(APPEND header_units ${unit_file})
endforeach()
add_library(facedrive_header_units OBJECT ${header_units})
target_link_libraries(facedrive_header_units PRIVATE facedrive::engine facedrive::vulkan)

# The include graph follows the layout (layout/check_include_graph.cmake says the rules).
add_test(NAME layout_include_graph
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_include_graph.cmake)

# The C++ follows .clang-format (scripts/format.sh applies it).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME layout_clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
endif()

# The C interface's library exports what its header declares and nothing else.
if(TARGET facedrive_c)
  add_test(NAME layout_c_exports
    COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:facedrive_c> -DHEADER=${PROJECT_SOURCE_DIR}/host/c/include/facedrive.h -DNM=${CMAKE_NM}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_c_exports.cmake)
endif()

# What an embedder of baked rigs includes reads none of the precompute's headers.
get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(runtime_includes ${PROJECT_SOURCE_DIR}/engine/runtime/include ${PROJECT_BINARY_DIR}/generated/include ${PROJECT_SOURCE_DIR}/host/vulkan/include
                     ${eigen_includes} ${Vulkan_INCLUDE_DIRS})
add_test(NAME layout_runtime_headers
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DINCLUDES=${runtime_includes}" -DRUNTIME_INCLUDE=${PROJECT_SOURCE_DIR}/engine/runtime/include
          -DVULKAN_INCLUDE=${PROJECT_SOURCE_DIR}/host/vulkan/include -DOUT=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_runtime_headers.cmake)

# The consumers animate a baked rig that the command line made: the demo's face, baked.
if(TARGET facedrive)
  set(package_rig ${CMAKE_CURRENT_BINARY_DIR}/package_rig)
  add_test(NAME package_baked_rig
    COMMAND sh -c "$<TARGET_FILE:facedrive> demo --out ${package_rig} --frames 2 --preview-size 16 --quiet && $<TARGET_FILE:facedrive> bake --rig ${package_rig}/rig.json --out ${package_rig}/face.fdrig --quiet")
  set_tests_properties(package_baked_rig PROPERTIES FIXTURES_SETUP baked_package_rig)

  # The installed package: install into the build tree, then configure, build and run a
  # separate consumer project (the README's embed snippet) with find_package.
  add_test(NAME package_install
    COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${CMAKE_CURRENT_BINARY_DIR}/package_prefix)
  set_tests_properties(package_install PROPERTIES FIXTURES_SETUP installed_package)
  add_test(NAME package_consumer
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/package ${CMAKE_CURRENT_BINARY_DIR}/package_consumer
            --build-generator ${CMAKE_GENERATOR}
            --build-options -DCMAKE_PREFIX_PATH=${CMAKE_CURRENT_BINARY_DIR}/package_prefix -DCMAKE_BUILD_TYPE=Release
                            -DFACEDRIVE_README=${PROJECT_SOURCE_DIR}/README.md
            --test-command facedrive_consumer ${package_rig}/face.fdrig)
  set_tests_properties(package_consumer PROPERTIES FIXTURES_REQUIRED "installed_package;baked_package_rig" ENVIRONMENT "MAKEFLAGS=-j2" TIMEOUT 900)
  # The Python package as cmake --install lays it out: importable from there, it loads the baked rig.
  if(TARGET _facedrive)
    set(python_prefix ${CMAKE_CURRENT_BINARY_DIR}/package_prefix/${FACEDRIVE_PYTHON_INSTALL_DIR})
    add_test(NAME package_python
      COMMAND ${FACEDRIVE_PYTHON} -c "import sys, facedrive; assert facedrive.__file__.startswith(sys.argv[1]), facedrive.__file__; print(facedrive.load_rig(sys.argv[2]))"
              ${python_prefix} ${package_rig}/face.fdrig)
    set_tests_properties(package_python PROPERTIES FIXTURES_REQUIRED "installed_package;baked_package_rig" ENVIRONMENT "PYTHONPATH=${python_prefix}")
    # The installed `facedrive batch` finds the installed package by itself (no PYTHONPATH).
    add_test(NAME package_batch
      COMMAND ${CMAKE_CURRENT_BINARY_DIR}/package_prefix/${CMAKE_INSTALL_BINDIR}/facedrive batch ${package_rig}/capture.csv --rig ${package_rig}/face.fdrig
              --out ${CMAKE_CURRENT_BINARY_DIR}/package_batch --workers 1 --quiet)
    set_tests_properties(package_batch PROPERTIES FIXTURES_REQUIRED "installed_package;baked_package_rig" ENVIRONMENT "PYTHONPATH="
                                                  PASS_REGULAR_EXPRESSION "\"done\": 1|\"skipped\": 1" TIMEOUT 120)
  endif()
  # The C interface from a C11 program built against the installed package.
  if(TARGET facedrive_c)
    add_test(NAME package_c_consumer
      COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/c_interface ${CMAKE_CURRENT_BINARY_DIR}/package_c_consumer
              --build-generator ${CMAKE_GENERATOR}
              --build-options -DCMAKE_PREFIX_PATH=${CMAKE_CURRENT_BINARY_DIR}/package_prefix -DCMAKE_BUILD_TYPE=Release
              --test-command facedrive_c_consumer ${package_rig}/face.fdrig)
    set_tests_properties(package_c_consumer PROPERTIES FIXTURES_REQUIRED "installed_package;baked_package_rig" TIMEOUT 300)
  endif()
  # The same consumer with add_subdirectory of the source tree (its own build of what it links).
  add_test(NAME subdirectory_consumer
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/package ${CMAKE_CURRENT_BINARY_DIR}/subdirectory_consumer
            --build-generator ${CMAKE_GENERATOR}
            --build-options -DFACEDRIVE_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release
            --test-command facedrive_consumer ${package_rig}/face.fdrig)
  set_tests_properties(subdirectory_consumer PROPERTIES FIXTURES_REQUIRED baked_package_rig ENVIRONMENT "MAKEFLAGS=-j2" TIMEOUT 900)
endif()
