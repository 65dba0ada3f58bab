#pragma once
/// \file mesh_landmarks.h
/// Where the 68 facial landmarks lie on a head, found without picking vertices: its neutral
/// face rendered by the preview renderer (skin-shaded or its colour map, from the front and turned a little
/// each way), dlib's detector and shape predictor run on each render, and each point cast
/// back along its camera ray onto the surface (docs/VIDEO.md). The jaw line's points come
/// from the front view alone: turned, the silhouette is another curve of the skin.

#include <string>
#include <vector>

#include <facedrive/core/result.h>
#include <facedrive/runtime/mesh.h>
#include <facedrive/runtime/rig_runtime.h>
#include <facedrive/standalone/standalone_device.h>
#include <facedrive/video/face_landmark_detector.h>

namespace fd::video {

struct MeshLandmarkOptions {
    int size = 640;                                    ///< the renders' pixels a side
    std::vector<double> yawDegrees{0.0, -15.0, 15.0};  ///< the views: turns of the head about its vertical axis (the first is the front)
    std::string modelPath = kDefaultShapePredictor;
    std::vector<float> colors;  ///< #V x 3 RGB per vertex (a colour map's: mesh_colors.h); empty: a neutral skin
};

struct MeshLandmarks {
    std::vector<FeaturePoint> features;  ///< 68, named faceLandmarkNames(), on distinct vertices
    int views = 0, viewsWithFace = 0;
    /// Per landmark: how far apart the views that agree put it on the surface (mesh units; 0 from one view).
    std::vector<double> spread;
};

/// Finds the landmarks on `mesh` (+Y up, +Z out of the face, as facedrive's renders look at
/// it). Fails naming `meshName`, with advice, when the front render shows the detector no face.
Result<MeshLandmarks> findMeshLandmarks(standalone::StandaloneDevice& device, const Mesh& mesh, const MeshLandmarkOptions& options,
                                        const std::string& meshName);

}  // namespace fd::video
