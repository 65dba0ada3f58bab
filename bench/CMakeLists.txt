# Benchmark programs: they print numbers, they never pass or fail on time.
add_executable(facedrive_geodesics_bench geodesics_bench.cpp)
target_link_libraries(facedrive_geodesics_bench PRIVATE fd::engine)

add_executable(facedrive_soak soak.cpp)
target_link_libraries(facedrive_soak PRIVATE fd::engine fd::vulkan_standalone)
