# The live path's network side: facedrive's OSC frame protocol (liblo) and UDP sockets.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET liblo)
add_library(facedrive_live STATIC
  src/latency_samples.cpp
  src/live_session.cpp
  src/osc_frames.cpp
  src/osc_weights.cpp
  src/udp_socket.cpp
)
add_library(facedrive::live ALIAS facedrive_live)
target_include_directories(facedrive_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(facedrive_live PUBLIC facedrive::engine PRIVATE PkgConfig::LIBLO)
target_compile_options(facedrive_live PRIVATE -Wall -Wextra)
