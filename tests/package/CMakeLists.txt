# A renderer-like consumer of facedrive. By default it finds the installed package
# (find_package with CMAKE_PREFIX_PATH); with -DFACEDRIVE_SOURCE_DIR it pulls the source
# tree in with add_subdirectory instead. Either way it compiles the "Embed in your
# renderer" code block of the README verbatim and runs it on a device it creates itself
# with the system's Vulkan loader, on the baked rig its command line names (`facedrive
# bake` made it). It links facedrive::vulkan alone, so the runtime and nothing of the precompute.
cmake_minimum_required(VERSION 3.20)
project(facedrive_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(FACEDRIVE_SOURCE_DIR "" CACHE PATH "facedrive source tree (empty: use the installed package)")
set(FACEDRIVE_README "" CACHE FILEPATH "README.md whose embed snippet is compiled")

if(FACEDRIVE_SOURCE_DIR)
  # Only what the consumer links is built: the runtime, the Vulkan runtime, the shaders.
  add_subdirectory(${FACEDRIVE_SOURCE_DIR} facedrive EXCLUDE_FROM_ALL)
  set(FACEDRIVE_README ${FACEDRIVE_SOURCE_DIR}/README.md)
else()
  find_package(facedrive 0.2 REQUIRED)
endif()
find_package(Vulkan REQUIRED)

file(READ ${FACEDRIVE_README} readme)
string(REGEX MATCH "<!-- embed-snippet-begin -->\n```cpp\n(.*)```\n<!-- embed-snippet-end -->" found "${readme}")
if(NOT found)
  message(FATAL_ERROR "${FACEDRIVE_README} has no embed snippet between the embed-snippet markers")
endif()
file(WRITE ${CMAKE_BINARY_DIR}/readme_embed_snippet.h "${CMAKE_MATCH_1}")

add_executable(facedrive_consumer main.cpp)
target_include_directories(facedrive_consumer PRIVATE ${CMAKE_BINARY_DIR})
target_link_libraries(facedrive_consumer PRIVATE facedrive::vulkan Vulkan::Vulkan)
target_compile_options(facedrive_consumer PRIVATE -Wno-missing-field-initializers)
