#include <facedrive/toolkit/motion_difference.h>

#include <cmath>

#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/runtime/frame_params.h>

namespace fd::toolkit {

double motionDifference(const RigRuntime& rig, const RigRuntime& reference, const std::vector<Eigen::MatrixX3d>& targets, DeformationMethod method) {
    double difference = 0, motion = 0;
    std::vector<float> a(3 * static_cast<size_t>(rig.mesh.vertexCount())), b(a.size());
    for (const Eigen::MatrixX3d& frame : targets) {
        evaluateOnCpu(rig.tables, *prepareFrame(rig, frame, method, 0.5), a.data());
        evaluateOnCpu(reference.tables, *prepareFrame(reference, frame, method, 0.5), b.data());
        for (size_t i = 0; i < a.size(); ++i) {
            difference += (a[i] - b[i]) * static_cast<double>(a[i] - b[i]);
            const double moved = b[i] - reference.tables.restPositions[i];
            motion += moved * moved;
        }
    }
    return motion > 0 ? std::sqrt(difference / motion) : 0.0;
}

}  // namespace fd::toolkit
