# A real window showing the live face (GLFW, Debian's libglfw3-dev): a swapchain, frames in
# flight, the face's GpuRig recording into the window's command buffers and vertex buffer.
find_package(glfw3 3.3 REQUIRED)
add_library(facedrive_window STATIC src/face_window.cpp)
add_library(facedrive::window ALIAS facedrive_window)
target_include_directories(facedrive_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(facedrive_window PUBLIC facedrive::preview PRIVATE glfw)
target_compile_options(facedrive_window PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
