# facedrive from Python: the compiled module _facedrive (pybind11) inside the package
# facedrive/ (numpy views of its buffers, typed results, stubs). The build tree holds the
# package as it is installed: PYTHONPATH=<build>/python imports it.
find_package(pybind11 2.10 CONFIG)
if(NOT pybind11_FOUND)
  message(WARNING "pybind11 not found (Debian: pybind11-dev python3-pybind11): the Python module is not built")
  return()
endif()

pybind11_add_module(_facedrive MODULE
  src/animation.cpp
  src/buffers.cpp
  src/errors.cpp
  src/files.cpp
  src/module.cpp
  src/rigs.cpp
  src/video.cpp
)
set(FACEDRIVE_PYTHON ${Python_EXECUTABLE} CACHE INTERNAL "The Python the module is built for (its tests run it)")
target_link_libraries(_facedrive PRIVATE facedrive::engine facedrive::standalone facedrive::toolkit facedrive::video)
target_compile_options(_facedrive PRIVATE -Wall -Wextra)
set(package_dir ${CMAKE_BINARY_DIR}/python/facedrive)
set_target_properties(_facedrive PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
set(package_files __init__.py _facedrive.pyi py.typed _batch.py _batch_takes.py _batch_worker.py)
foreach(file ${package_files})
  configure_file(facedrive/${file} ${package_dir}/${file} COPYONLY)
endforeach()

# Installed beside the interpreter's own packages under the prefix: with the default
# /usr/local on Debian, /usr/local/lib/python3.11/dist-packages, on the path of Debian's
# python3 and of the Blender that embeds it.
if(Python_SITEARCH MATCHES "dist-packages")
  set(default_dir "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages")
else()
  set(default_dir "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages")
endif()
set(FACEDRIVE_PYTHON_INSTALL_DIR "${default_dir}" CACHE STRING "Where cmake --install puts the facedrive package (relative: under the prefix)")
# `facedrive batch` runs the package's Dask scheduling (facedrive._batch) with this Python.
if(TARGET facedrive)
  target_compile_definitions(facedrive PRIVATE FACEDRIVE_PYTHON_EXECUTABLE="${Python_EXECUTABLE}"
                                               FACEDRIVE_PYTHON_INSTALL_DIR="${FACEDRIVE_PYTHON_INSTALL_DIR}")
endif()
install(TARGETS _facedrive LIBRARY DESTINATION ${FACEDRIVE_PYTHON_INSTALL_DIR}/facedrive COMPONENT python)
list(TRANSFORM package_files PREPEND facedrive/)
install(FILES ${package_files} DESTINATION ${FACEDRIVE_PYTHON_INSTALL_DIR}/facedrive COMPONENT python)
