# facedrive::vulkan: the embeddable Vulkan compute evaluator. Takes borrowed handles and
# loads its own function table, so it links no Vulkan loader and defines no global symbols.
add_library(facedrive_vulkan STATIC
  src/device_evaluator.cpp
  src/gpu_batch.cpp
  src/gpu_buffer.cpp
  src/dispatch_shape.cpp
  src/gpu_rig.cpp
  src/vulkan_functions.cpp
)
add_library(facedrive::vulkan ALIAS facedrive_vulkan)
set_target_properties(facedrive_vulkan PROPERTIES EXPORT_NAME vulkan OUTPUT_NAME facedrive_vulkan)
target_include_directories(facedrive_vulkan PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# No prototypes inside the library: every call goes through its own function table.
target_compile_definitions(facedrive_vulkan PRIVATE VK_NO_PROTOTYPES)
# The SPIR-V is compiled into the library: its headers are needed only while building it.
target_link_libraries(facedrive_vulkan PUBLIC facedrive::runtime Vulkan::Headers PRIVATE $<BUILD_INTERFACE:facedrive_shader_headers>)
# {sType} initialisers zero the rest of a Vulkan struct on purpose.
target_compile_options(facedrive_vulkan PRIVATE -Wall -Wextra -Wno-missing-field-initializers)

install(TARGETS facedrive_vulkan EXPORT facedriveTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/facedrive DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
