# A renderer-like downstream project: it pulls facedrive in with add_subdirectory and
# compiles the "Embed in your renderer" code block of the README verbatim, then runs it.
cmake_minimum_required(VERSION 3.20)
project(facedrive_downstream LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(FACEDRIVE_SOURCE_DIR "" CACHE PATH "facedrive source tree")
set(FACEDRIVE_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(FACEDRIVE_BUILD_TOOLS OFF CACHE BOOL "" FORCE)
add_subdirectory(${FACEDRIVE_SOURCE_DIR} facedrive)

file(READ ${FACEDRIVE_SOURCE_DIR}/README.md readme)
string(REGEX MATCH "<!-- embed-snippet-begin -->\n```cpp\n(.*)```\n<!-- embed-snippet-end -->" found "${readme}")
if(NOT found)
  message(FATAL_ERROR "README.md has no embed snippet between the embed-snippet markers")
endif()
file(WRITE ${CMAKE_BINARY_DIR}/readme_embed_snippet.h "${CMAKE_MATCH_1}")

add_executable(downstream_embed main.cpp)
target_include_directories(downstream_embed PRIVATE ${CMAKE_BINARY_DIR})
target_link_libraries(downstream_embed PRIVATE fd::vulkan fd::vulkan_standalone)
target_compile_options(downstream_embed PRIVATE -Wno-missing-field-initializers)
