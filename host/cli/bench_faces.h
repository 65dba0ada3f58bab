#pragma once
// `facedrive bench --faces N`: many faces per frame, batched against recorded one by one.
#include <string>

namespace fd::cli {

struct FacesBenchArgs {
    std::string faces;    ///< comma-separated face counts
    int vertices = 2000;  ///< approximate vertices per face
    int features = 60;
    std::string method = "hybrid";
    std::string backend = "all";
    int frames = 20;
    bool normals = true;
    bool json = false;
};

/// Prints one row per backend, face count and mode (single, separate, batched); exit status.
int runFacesBench(const FacesBenchArgs& args);

}  // namespace fd::cli
