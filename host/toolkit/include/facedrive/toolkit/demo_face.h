#pragma once
/// \file demo_face.h
/// The built-in face and performance of `facedrive demo`: a procedural face (ellipsoidal
/// front with nose, brow ridge and chin, open mouth slit and eye openings), about 40
/// named feature points, and a source actor's markers performing jaw open, smile, brow
/// raise and blinks.

#include <string>
#include <vector>

#include <facedrive/capture/marker_set.h>
#include <facedrive/runtime/mesh.h>
#include <facedrive/runtime/rig_runtime.h>

namespace fd::toolkit {

/// A face ready to rig: mesh in centimetres, +Y up, +Z out of the face, +X its left.
struct DemoFace {
    Mesh mesh;
    std::vector<FeaturePoint> features;
    std::vector<std::string> stabilize;  ///< features on rigid skin (forehead, temples)
};

/// Builds the face; `rows` grid rows (about 1.2 rows per column), so vertex count grows
/// as rows^2 (rows = 80 gives about 5,000 vertices).
DemoFace makeDemoFace(int rows = 80);

/// A procedural face of about `vertices` vertices (the benchmarks' faces).
DemoFace makeDemoFaceOfSize(int vertices);

/// Farthest-point sampling: n well-spread feature vertices named B0, B1, ..., deterministic.
std::vector<FeaturePoint> spreadFeatures(const Mesh& mesh, int n);

/// Target-space displacement of every feature at time t in [0, 1] of the performance
/// (n x 3, centimetres): what an ideal retargeting would produce.
Eigen::MatrixX3d demoFeatureMotion(const DemoFace& face, double t);

/// The source actor's capture: the face's features under a similarity transform (a
/// differently sized and placed actor) plus the performance, with rigid head motion on
/// top (up to 5 degrees, 1.5 cm), labels = feature names.
MarkerSet makeDemoCapture(const DemoFace& face, int frames = 120, double rateHz = 30.0);

}  // namespace fd::toolkit
