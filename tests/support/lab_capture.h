#pragma once
// Synthetic lab captures with a known answer, made from the built-in demo face: what a
// new user brings (a Z-up lab frame in millimetres, the head moving and turning, a rigid
// headband of markers off the skin, gaps), and the same face cut along seams.
#include <string>
#include <vector>

#include <facedrive/capture/marker_set.h>
#include <facedrive/numerics/rigid_alignment.h>
#include <facedrive/runtime/mesh.h>
#include <facedrive/toolkit/demo_face.h>

namespace fd::test {

/// What was done to the face to make the capture.
struct LabCaptureTruth {
    SimilarityTransform labFromFace;            ///< face (cm, Y up) -> lab (mm, Z up, facing a diagonal)
    std::vector<std::string> band;              ///< the headband's marker labels (off the skin, rigid with the head)
    std::vector<Eigen::Matrix3d> headRotation;  ///< per frame, the head's rotation in the face's frame
};

/// The demo performance seen in a lab: every feature a marker, plus four headband
/// markers 1.5 cm in front of the forehead; the head nods and turns up to 10 degrees and
/// moves up to 3 cm; `gapFraction` of the samples (never in frame 0) are missing.
MarkerSet makeLabCapture(const toolkit::DemoFace& face, int frames, double gapFraction, LabCaptureTruth& truth);

/// `mesh` cut along x = 0 the way an exporter splits a UV seam: every vertex shared by
/// triangles on both sides gets a copy (appended after the originals) that the triangles
/// with x > 0 use instead. `copyOf` maps each copy to its original.
Mesh cutAlongSeam(const Mesh& mesh, std::vector<int>& copyOf);

}  // namespace fd::test
