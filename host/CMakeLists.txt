# Everything that talks to a device or a person, above the CPU engine:
#   vulkan      facedrive::vulkan, the embeddable compute runtime (installed)
#   c           facedrive::c, the C interface (facedrive.h, libfacedrive.so; installed)
#   standalone  facedrive's own instance and device through volk, and an Evaluator on it
#   preview     the preview shading, and the headless renderer (a graphics pipeline to PNG)
#   window      a real window showing the live face through the embeddable runtime (GLFW)
#   toolkit     what the programs share beyond the library: the demo face, procedural
#               meshes, fidelity measures, allocator tuning
#   video       videos as captures: FFmpeg decoding, dlib's landmarks, landmarks found on a head
#   live        the live path's network side: the OSC frame protocol (liblo), UDP sockets
#   viewer      the web page of `facedrive view`, three.js embedded at build time
#   python      the Python module (pybind11) and its package
#   blender     the Blender add-on (Python, over the module)
#   qt          facedrive-qt: the face inside Qt Quick's own Vulkan frame (where Qt 6 is found)
#   cli         the facedrive command line
add_subdirectory(vulkan)
if(FACEDRIVE_BUILD_C)
  add_subdirectory(c)
endif()
if(FACEDRIVE_BUILD_TOOLS OR FACEDRIVE_BUILD_TESTS OR FACEDRIVE_BUILD_FUZZERS OR FACEDRIVE_BUILD_PYTHON)
  add_subdirectory(toolkit)
  add_subdirectory(standalone)
  add_subdirectory(preview)
  add_subdirectory(window)
  add_subdirectory(video)
  add_subdirectory(live)
endif()
if(FACEDRIVE_BUILD_TOOLS)
  add_subdirectory(viewer)
  add_subdirectory(cli)
  if(FACEDRIVE_BUILD_QT)
    add_subdirectory(qt)
  endif()
endif()
if(FACEDRIVE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
