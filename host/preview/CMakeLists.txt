# The preview shading (a depth-tested graphics pipeline) and the headless renderer that draws poses of a
# mesh into host memory (facedrive render, demo's preview.png).
add_library(facedrive_preview STATIC src/device_image.cpp src/preview_pipeline.cpp src/preview_renderer.cpp)
add_library(facedrive::preview ALIAS facedrive_preview)
target_include_directories(facedrive_preview PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(facedrive_preview PUBLIC facedrive::standalone PRIVATE facedrive_shader_headers)
target_compile_options(facedrive_preview PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
