# A C11 program against the installed package's C interface (facedrive::c, facedrive.h),
# built as an engine's plugin would be: -std=c11 -Wall -Werror, no C++ compiler. It brings
# its own Vulkan device (the system's loader) for the Vulkan half.
cmake_minimum_required(VERSION 3.20)
project(facedrive_c_consumer LANGUAGES C)
find_package(facedrive 0.2 REQUIRED)
find_package(Vulkan REQUIRED)
add_executable(facedrive_c_consumer c_interface_test.c)
set_target_properties(facedrive_c_consumer PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(facedrive_c_consumer PRIVATE -Wall -Wextra -Werror)
target_link_libraries(facedrive_c_consumer PRIVATE facedrive::c Vulkan::Vulkan m)
