# Videos as captures: frames decoded by FFmpeg's libraries, facial landmarks tracked by
# dlib (its HOG face detector and 68-point shape predictor, the model from Debian's
# libdlib-data), and the landmarks found on a head by rendering it with the preview renderer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil libavdevice)
find_package(dlib REQUIRED)
add_library(facedrive_video STATIC
  src/face_landmark_detector.cpp
  src/landmark_tracking.cpp
  src/mesh_colors.cpp
  src/mesh_landmarks.cpp
  src/video_capture.cpp
  src/video_rig.cpp
  src/video_source.cpp
)
add_library(facedrive::video ALIAS facedrive_video)
target_include_directories(facedrive_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(facedrive_video PUBLIC facedrive::engine facedrive::preview PRIVATE PkgConfig::FFMPEG dlib::dlib)
target_compile_options(facedrive_video PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
