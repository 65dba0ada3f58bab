# libFuzzer harnesses for every reader (scripts/fuzz.sh builds them with clang into
# build-fuzz/ and runs them). The engine is built with -fsanitize=fuzzer-no-link so
# libFuzzer sees its coverage.
foreach(harness c3d trc csv landmarks gltf obj rig_json pc2 baked_rig)
  add_executable(fuzz_${harness} fuzz_${harness}.cpp)
  target_link_libraries(fuzz_${harness} PRIVATE facedrive::engine)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()

# The live protocol's datagram decoder (host/live), against liblo's message decoder.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBLO_FUZZ REQUIRED IMPORTED_TARGET liblo)
add_executable(fuzz_osc_frame fuzz_osc_frame.cpp)
target_link_libraries(fuzz_osc_frame PRIVATE facedrive::live PkgConfig::LIBLO_FUZZ)
target_link_options(fuzz_osc_frame PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_make_seeds make_seeds.cpp)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fuzz_make_seeds PRIVATE facedrive::engine facedrive::toolkit facedrive::live)
