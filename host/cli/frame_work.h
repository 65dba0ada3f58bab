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

/// `blendEntries`: the blendshape table's entries a frame reads (those of shapes with a
/// non-zero weight), for the blendshape methods.
inline FrameWork frameWork(const RigTables& rig, DeformationMethod method, int features, bool normals, double blendEntries = 0) {
    const double nv = rig.vertexCount, n = features;
    FrameWork w{0, 0, 24 * nv};
    const FrameWork rbf{15 * n * nv, n * nv, 0};  // 3 sub, 3 mul, 3 add, sqrt, 3 mul-add pairs per feature
    const FrameWork pbw{45 * nv, 0, 24 * nv};     // 3 features: distance, weight, weighted sum; index and weight tables
    switch (method) {
        case DeformationMethod::Rbf: w.flops += rbf.flops, w.sqrts += rbf.sqrts; break;
        case DeformationMethod::Pbw: w.flops += pbw.flops, w.bytes += pbw.bytes; break;
        case DeformationMethod::Hybrid: w.flops += rbf.flops + pbw.flops + 9 * nv, w.sqrts += rbf.sqrts, w.bytes += pbw.bytes; break;
        case DeformationMethod::Grbf: w.flops += 8 * n * nv, w.sqrts += n * nv, w.bytes += 4 * n * nv; break;  // the float geodesic table
        case DeformationMethod::Biharmonic:
        case DeformationMethod::Blendshapes:  // the residual
            w.flops += 6.0 * kBiharmonicWeightsPerVertex * nv, w.bytes += (rig.biharmonicCompact.empty() ? 8.0 : 4.0) * kBiharmonicWeightsPerVertex * nv;
            break;
        case DeformationMethod::BlendshapesOnly: break;
    }
    if (usesBlendshapes(method))  // per entry read: a shape's block of 3 x 64 floats, a multiply-add each, and its shape index
        w.flops += 6.0 * kBlendshapeBlock * blendEntries, w.bytes += (12.0 * kBlendshapeBlock + 4) * blendEntries + 4.0 * (nv / kBlendshapeBlock + 1);
    if (normals) {  // per fan triangle: two edges, a cross product, a sum; then normalise
        const double ring = static_cast<double>(rig.vertexFans.ring.size());
        w.flops += 18 * ring + 6 * nv, w.sqrts += nv, w.bytes += 4 * ring + 4 * nv + 12 * nv;
    }
    return w;
}

}  // namespace fd::cli
