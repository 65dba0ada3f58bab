#include <facedrive/capture/plausibility.h>
#include <facedrive/mesh/mesh_topology.h>

namespace fd {

double faceSize(const RigRuntime& rig) { return boundingBoxDiagonal(rig.featureRest); }

std::vector<MarkerJump> findMarkerJumps(const FeatureFrames& frames, double limit) {
    std::vector<MarkerJump> jumps;
    for (int k = 1; k < frames.frameCount(); ++k)
        for (int i = 0; i < static_cast<int>(frames.positions[k].rows()); ++i) {
            const double d = (frames.positions[k].row(i) - frames.positions[k - 1].row(i)).norm();
            if (d > limit) jumps.push_back({k, i, d});  // false for NaN: a missing feature never jumps
        }
    return jumps;
}

}  // namespace fd
