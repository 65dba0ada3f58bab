# facedrive::c, the C interface (facedrive.h): one shared library, libfacedrive.so, over the
# runtime, the engine (rig files' precompute) and the Vulkan runtime; it exports the fd_
# functions and nothing else.
add_library(facedrive_c SHARED
  src/errors.cpp
  src/rig_api.cpp
  src/solver_api.cpp
  src/vulkan_api.cpp
)
add_library(facedrive::c ALIAS facedrive_c)
set_target_properties(facedrive_c PROPERTIES EXPORT_NAME c OUTPUT_NAME facedrive VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                             CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                             LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
target_include_directories(facedrive_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(facedrive_c PRIVATE FD_BUILDING_C_API)
# Its users see the C header and the Vulkan headers' types, nothing of C++.
target_link_libraries(facedrive_c PUBLIC Vulkan::Headers PRIVATE facedrive::engine facedrive::vulkan)
target_link_options(facedrive_c PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
target_compile_options(facedrive_c PRIVATE -Wall -Wextra)

install(TARGETS facedrive_c EXPORT facedriveCTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/facedrive.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The C# binding (P/Invoke, as a Unity native plugin calls it), for projects to copy.
install(FILES csharp/Facedrive.cs DESTINATION ${CMAKE_INSTALL_DATADIR}/facedrive/csharp)
