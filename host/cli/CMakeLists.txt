# The facedrive command line.
find_package(CLI11 REQUIRED)
add_executable(facedrive
  main.cpp
  backend.cpp
  bench_faces.cpp
  cleaning_options.cpp
  cmd_animate.cpp
  cmd_bake.cpp
  cmd_batch.cpp
  cmd_bench.cpp
  cmd_convert.cpp
  cmd_demo.cpp
  cmd_eval.cpp
  cmd_export.cpp
  cmd_geodesics.cpp
  cmd_info.cpp
  cmd_live.cpp
  cmd_render.cpp
  cmd_stream.cpp
  cmd_rig.cpp
  cmd_track.cpp
  cmd_transfer.cpp
  cmd_view.cpp
  deformation_options.cpp
  gltf_options.cpp
  machine_rates.cpp
  precompute_progress.cpp
  rig_input.cpp
  stop_signal.cpp
  live_video.cpp
  video_input.cpp
)
target_link_libraries(facedrive PRIVATE facedrive::engine facedrive::live facedrive::toolkit facedrive::standalone facedrive::preview facedrive::window facedrive::video
                                        CLI11::CLI11 OpenMP::OpenMP_CXX)
target_compile_options(facedrive PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
if(TARGET facedrive_viewer_assets)
  target_link_libraries(facedrive PRIVATE facedrive_viewer_assets)
  target_compile_definitions(facedrive PRIVATE FACEDRIVE_HAVE_VIEWER=1)
endif()
set_target_properties(facedrive PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})  # build/facedrive
install(TARGETS facedrive RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
