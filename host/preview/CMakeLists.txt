# Pictures of faces: the preview shading (a depth-tested graphics pipeline any colour
# target can use), the headless renderer that draws poses into host memory, and what
# `render` and `demo` make with it: heat maps and legends, framed cameras, labelled
# sheets, PNG files (libpng) and MP4 video (the ffmpeg program).
find_package(PNG REQUIRED)
add_library(facedrive_preview STATIC
  src/device_image.cpp
  src/frame_previewer.cpp
  src/preview_colors.cpp
  src/preview_image.cpp
  src/preview_pipeline.cpp
  src/preview_renderer.cpp
  src/vertex_texture.cpp
  src/video_writer.cpp
)
add_library(facedrive::preview ALIAS facedrive_preview)
target_include_directories(facedrive_preview PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(facedrive_preview PUBLIC facedrive::standalone PRIVATE facedrive_shader_headers PNG::PNG)
target_compile_options(facedrive_preview PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
