# Checks that #include <facedrive/...> lines follow the layout (run by ctest:
# cmake -DSOURCE_DIR=<repo> -P check_include_graph.cmake). The rules:
# - the engine's areas form layers, each including only itself and the layers before it:
#     core, numerics, mesh, geodesics, deform, capture, io
# - the engine includes nothing of host/ (no Vulkan, no tools);
# - the embeddable runtime (facedrive/vulkan) includes only the engine and itself, so the
#   installed headers never name a header that is not installed.
set(layers core numerics mesh geodesics deform capture io)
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

set(below "")
foreach(layer ${layers})
  list(APPEND below ${layer})
  file(GLOB_RECURSE files ${SOURCE_DIR}/engine/include/facedrive/${layer}/*.h ${SOURCE_DIR}/engine/src/${layer}/*.cpp
                          ${SOURCE_DIR}/engine/src/${layer}/*.h)
  if(NOT files)
    message(FATAL_ERROR "layout: engine area '${layer}' has no files (rules out of date?)")
  endif()
  foreach(file ${files})
    check_file(${file} "${below}")
  endforeach()
endforeach()

file(GLOB_RECURSE files ${SOURCE_DIR}/host/vulkan/include/*.h ${SOURCE_DIR}/host/vulkan/src/*.cpp)
foreach(file ${files})
  check_file(${file} "${layers};vulkan")
endforeach()

if(failures)
  message(FATAL_ERROR "include graph: these includes break the layout:${failures}")
endif()
message(STATUS "include graph follows the layout")
