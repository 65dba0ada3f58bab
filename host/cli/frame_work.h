#pragma once
/// \file frame_work.h
/// The arithmetic and memory traffic of one CPU frame, counted from the evaluator's
/// loops (engine/src/deform/cpu_evaluator.cpp), for the benchmark's roofline. Per vertex with n
/// features: rest position read and position written (24 bytes); the method's tables;
/// flops as the loops do them (FMA counted as 2, a division as 1).

#include <facedrive/runtime/deformation_method.h>
#include <facedrive/runtime/rig_tables.h>

namespace fd::cli {

struct FrameWork {
    double flops = 0, sqrts = 0, bytes = 0;
};

inline FrameWork frameWork(const RigTables& rig, DeformationMethod method, int features, bool normals) {
    const double nv = rig.vertexCount, n = features;
    FrameWork w{0, 0, 24 * nv};
    const FrameWork rbf{15 * n * nv, n * nv, 0};  // 3 sub, 3 mul, 3 add, sqrt, 3 mul-add pairs per feature
    const FrameWork pbw{45 * nv, 0, 24 * nv};     // 3 features: distance, weight, weighted sum; index and weight tables
    switch (method) {
        case DeformationMethod::Rbf: w.flops += rbf.flops, w.sqrts += rbf.sqrts; break;
        case DeformationMethod::Pbw: w.flops += pbw.flops, w.bytes += pbw.bytes; break;
        case DeformationMethod::Hybrid: w.flops += rbf.flops + pbw.flops + 9 * nv, w.sqrts += rbf.sqrts, w.bytes += pbw.bytes; break;
        case DeformationMethod::Grbf: w.flops += 8 * n * nv, w.sqrts += n * nv, w.bytes += 4 * n * nv; break;  // the float geodesic table
        case DeformationMethod::Biharmonic: w.flops += 6.0 * kBiharmonicWeightsPerVertex * nv, w.bytes += 8.0 * kBiharmonicWeightsPerVertex * nv; break;
    }
    if (normals) {  // per fan triangle: two edges, a cross product, a sum; then normalise
        const double ring = static_cast<double>(rig.vertexFans.ring.size());
        w.flops += 18 * ring + 6 * nv, w.sqrts += nv, w.bytes += 4 * ring + 4 * nv + 12 * nv;
    }
    return w;
}

}  // namespace fd::cli
