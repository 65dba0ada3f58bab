# facedrive-qt: facedrive inside a renderer that owns everything, Qt Quick rendering
# through Vulkan (Qt 6.4: Debian's qt6-base-dev, qt6-declarative-dev and the QML modules
# QtQuick, QtQuick.Controls and QtQuick.Layouts). Built where Qt is found.
find_package(Qt6 6.4 QUIET COMPONENTS Gui Quick)
if(NOT Qt6_FOUND)
  message(STATUS "Qt 6 Quick not found (Debian: qt6-base-dev qt6-declarative-dev): facedrive-qt is not built")
  return()
endif()
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
add_executable(facedrive_qt
  src/allocation_count.cpp
  src/driver_boundary.cpp
  src/face_renderer.cpp
  src/face_view.cpp
  src/live_source.cpp
  src/main.cpp
  src/pose_source.cpp
  src/take_player.cpp
  facedrive_qt.qrc
)
set_target_properties(facedrive_qt PROPERTIES OUTPUT_NAME facedrive-qt RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}  # build/facedrive-qt
                                              ENABLE_EXPORTS ON)  # its malloc counts the libraries' allocations too
target_link_libraries(facedrive_qt PRIVATE facedrive::engine facedrive::vulkan facedrive::preview facedrive::live Qt6::Gui Qt6::Quick)
target_compile_options(facedrive_qt PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
install(TARGETS facedrive_qt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
