# Benchmark programs: they print numbers, they never pass or fail on time.
add_executable(facedrive_geodesics_bench geodesics_bench.cpp)
target_link_libraries(facedrive_geodesics_bench PRIVATE facedrive::engine facedrive::toolkit)

add_executable(facedrive_soak soak.cpp)
target_link_libraries(facedrive_soak PRIVATE facedrive::engine facedrive::toolkit facedrive::standalone)

add_executable(facedrive_bake_bench bake_bench.cpp)
target_link_libraries(facedrive_bake_bench PRIVATE facedrive::engine facedrive::toolkit)

# scripts/live_allocations.sh: a whole process's allocations, preloaded.
add_library(facedrive_malloc_counter SHARED malloc_counter.c)
