// _facedrive: the compiled half of the facedrive Python package (pybind11). The package's
// __init__.py turns its buffers into numpy arrays and its dicts into typed results.
#include <pybind11/pybind11.h>

#include <facedrive/precompute/rig.h>
#include <facedrive/version.h>
#include "bindings.h"
#include "buffers.h"
#include "errors.h"

PYBIND11_MODULE(_facedrive, m) {
    m.doc() = "facedrive's engine: rigs, captures and their animation (use the facedrive package, which wraps this module)";
    m.attr("__version__") = FACEDRIVE_VERSION_STRING;
    m.attr("COARSE_VERTICES") = fd::kDefaultCoarseVertices;
    pybind11::register_exception<fd::python::FacedriveError>(m, "Error", PyExc_RuntimeError);
    fd::python::Buffer::bind(m);
    fd::python::bindFiles(m);
    fd::python::bindRigs(m);
    fd::python::bindAnimation(m);
    fd::python::bindVideo(m);
}
