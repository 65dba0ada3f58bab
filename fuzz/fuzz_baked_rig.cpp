// libFuzzer harness: the baked rig reader. Each input gets a valid checksum (its last
// four bytes), so that the fuzzer explores the sections behind it; a rig that loads must
// then evaluate every method it supports without reading out of bounds (ASan watches).
#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <facedrive/core/missing_samples.h>
#include <facedrive/runtime/baked_rig.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/runtime/frame_params.h>
#include "fuzz_invariants.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string bytes(reinterpret_cast<const char*>(data), size);
    if (bytes.size() >= 20) {
        const uint32_t crc = static_cast<uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size() - 4)));
        std::memcpy(&bytes[bytes.size() - 4], &crc, 4);
    }
    const auto baked = fd::parseBakedRig(bytes, fd::fuzz::kName);
    fd::fuzz::checkError(baked);
    if (!baked.ok()) return 0;
    const fd::RigRuntime& rig = baked->runtime;
    const fd::RigTables& t = rig.tables;
    const size_t nv = static_cast<size_t>(rig.mesh.vertexCount()), n = static_cast<size_t>(rig.featureCount());
    if (t.vertexCount != static_cast<int>(nv) || t.featureCount != static_cast<int>(n)) fd::fuzz::broken("tables sized as the mesh and features", "");
    if (t.pbwFeature.size() != 3 * nv || t.pbwWeight.size() != 3 * nv || t.restPositions.size() != 3 * nv || t.vertexFans.offsets.size() != nv + 1)
        fd::fuzz::broken("per-vertex tables of the vertex count", std::to_string(nv));
    if (n < 2 || n > static_cast<size_t>(fd::kMaxGpuFeatures)) fd::fuzz::broken("2 to kMaxGpuFeatures features", std::to_string(n));
    if (nv > 20000) return 0;  // evaluating is the point, not large inputs
    std::vector<float> positions(3 * nv), normals(3 * nv);
    for (fd::DeformationMethod method : fd::kAllMethods) {
        if (!rig.supports(method)) continue;
        Eigen::MatrixX3d target = rig.featureRest;
        target.row(0).setConstant(fd::kMissing);
        const auto frame = fd::prepareFrame(rig, target, method, 0.5);
        if (frame) fd::evaluateOnCpu(t, *frame, positions.data(), normals.data());
    }
    return 0;
}
