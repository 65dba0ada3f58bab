# fd::vulkan: the embeddable Vulkan compute evaluator. Takes borrowed handles and loads
# its own function table, so it links no Vulkan loader and defines no global symbols.
find_package(Vulkan REQUIRED)
add_library(facedrive_vulkan STATIC
  vulkan/gpu_buffer.cpp
  vulkan/gpu_rig.cpp
  vulkan/vulkan_functions.cpp
)
add_library(fd::vulkan ALIAS facedrive_vulkan)
target_include_directories(facedrive_vulkan PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(facedrive_vulkan PUBLIC VK_NO_PROTOTYPES)
target_link_libraries(facedrive_vulkan PUBLIC fd::engine Vulkan::Headers PRIVATE fd::shaders)
# {sType} initialisers zero the rest of a Vulkan struct on purpose.
target_compile_options(facedrive_vulkan PRIVATE -Wall -Wextra -Wno-missing-field-initializers)

# fd::vulkan_standalone: facedrive's own instance and device through volk (Debian's
# libvulkan-volk-dev ships volk.c to compile in), for the CLI, benchmarks and tests.
add_library(facedrive_vulkan_standalone STATIC
  vulkan/gpu_evaluator.cpp
  vulkan/preview_renderer.cpp
  vulkan/standalone_device.cpp
  /usr/include/volk.c
)
add_library(fd::vulkan_standalone ALIAS facedrive_vulkan_standalone)
target_link_libraries(facedrive_vulkan_standalone PUBLIC fd::vulkan ${CMAKE_DL_LIBS} PRIVATE fd::shaders)
target_compile_options(facedrive_vulkan_standalone PRIVATE -Wno-missing-field-initializers)
