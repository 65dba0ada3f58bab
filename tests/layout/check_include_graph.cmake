# Checks that #include <facedrive/...> lines follow the layout (run by ctest:
# cmake -DSOURCE_DIR=<repo> -P check_include_graph.cmake). The rules:
# - facedrive::runtime (engine/runtime/) is the bottom: core, then runtime, each including
#   only itself and what is before it; its build sees no other header, so the link rule
#   is the compiler's too;
# - the engine's areas form layers above it, each including only the runtime, itself and
#   the layers before it: numerics, mesh, geodesics, precompute, capture, io;
# - the engine includes nothing of host/ (no Vulkan, no tools);
# - the embeddable Vulkan runtime (facedrive/vulkan) includes only the runtime and itself,
#   so it links facedrive::runtime alone and installs no header it does not ship.
set(runtime_layers core runtime)
set(engine_layers numerics mesh geodesics precompute capture io)
set(failures "")

function(check_file file allowed)
  file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]facedrive/")
  foreach(line ${lines})
    string(REGEX MATCH "facedrive/([a-z_]+)/" _ "${line}")
    set(area "${CMAKE_MATCH_1}")
    if("${area}" STREQUAL "")  # facedrive/version.h and the like sit at the top
      continue()
    endif()
    list(FIND allowed ${area} found)
    if(found EQUAL -1)
      file(RELATIVE_PATH rel ${SOURCE_DIR} ${file})
      set(failures "${failures}\n  ${rel}: ${line} (allowed: ${allowed})")
    endif()
  endforeach()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

function(check_layers root layers below)
  foreach(layer ${layers})
    list(APPEND below ${layer})
    file(GLOB_RECURSE files ${root}/include/facedrive/${layer}/*.h ${root}/src/${layer}/*.cpp ${root}/src/${layer}/*.h)
    if(NOT files)
      message(FATAL_ERROR "layout: area '${layer}' has no files under ${root} (rules out of date?)")
    endif()
    foreach(file ${files})
      check_file(${file} "${below}")
    endforeach()
  endforeach()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

check_layers(${SOURCE_DIR}/engine/runtime "${runtime_layers}" "")
check_layers(${SOURCE_DIR}/engine "${engine_layers}" "${runtime_layers}")

file(GLOB_RECURSE files ${SOURCE_DIR}/host/vulkan/include/*.h ${SOURCE_DIR}/host/vulkan/src/*.cpp ${SOURCE_DIR}/host/vulkan/src/*.h)
foreach(file ${files})
  check_file(${file} "${runtime_layers};vulkan")
endforeach()

if(failures)
  message(FATAL_ERROR "include graph: these includes break the layout:${failures}")
endif()
message(STATUS "include graph follows the layout")
