# facedrive's own instance and device through volk (Debian's libvulkan-volk-dev ships
# volk.c to compile in), with the validation layer on request, for the CLI, benchmarks and
# tests; and an Evaluator that runs a GpuRig on it. Not part of the installed package: an
# embedder brings their own device.
find_package(Volk REQUIRED)
add_library(facedrive_standalone STATIC
  src/device_buffer.cpp
  src/device_clock.cpp
  src/evaluator_backend.cpp
  src/gpu_benchmarks.cpp
  src/gpu_evaluator.cpp
  src/standalone_device.cpp
  src/timestamp_queries.cpp
  ${VOLK_SOURCE}
)
add_library(facedrive::standalone ALIAS facedrive_standalone)
target_include_directories(facedrive_standalone PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${VOLK_INCLUDE_DIR})
target_link_libraries(facedrive_standalone PUBLIC facedrive::vulkan ${CMAKE_DL_LIBS})
# volk declares the entry points itself.
target_compile_definitions(facedrive_standalone PUBLIC VK_NO_PROTOTYPES)
target_compile_options(facedrive_standalone PRIVATE -Wno-missing-field-initializers)
