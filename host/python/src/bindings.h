#pragma once
// The parts of the module, each registering its functions and classes.
#include <pybind11/pybind11.h>

namespace fd::python {

void bindFiles(pybind11::module_& m);      // readers of meshes, captures, bases, caches, weights
void bindRigs(pybind11::module_& m);       // rig, bake, load_rig and the Rig
void bindAnimation(pybind11::module_& m);  // animate, the frame-by-frame Animator, truth
void bindVideo(pybind11::module_& m);      // track

}  // namespace fd::python
