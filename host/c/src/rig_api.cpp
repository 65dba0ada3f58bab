// fd_rig: a loaded rig (a baked one, or a rig file whose precompute runs at load) and its queries.
#include <facedrive/io/precompute_settings.h>
#include "handles.h"

using fd::c::checkCount;
using fd::c::fail;
using fd::c::guarded;

extern "C" {

fd_status fd_rig_load(const char* path, fd_rig** rig) {
    if (!rig) return fail(nullptr, FD_INVALID_ARGUMENT, "fd_rig_load: rig is NULL");
    *rig = nullptr;
    if (!path) return fail(nullptr, FD_INVALID_ARGUMENT, "fd_rig_load: path is NULL");
    return guarded(nullptr, [&] {
        auto loaded = fd::loadRig(path, fd::rigOptions(fd::PrecomputeSettings{}, fd::everyMethodButGrbf()));
        if (!loaded) return fail(nullptr, loaded.error());
        *rig = new fd_rig{std::make_shared<const fd::LoadedRig>(std::move(*loaded)), {}};
        return FD_OK;
    });
}

void fd_rig_free(fd_rig* rig) { delete rig; }
const char* fd_rig_error(const fd_rig* rig) { return rig ? rig->error.c_str() : "fd_rig_error: rig is NULL"; }

uint32_t fd_rig_vertex_count(const fd_rig* rig) { return rig ? static_cast<uint32_t>(rig->rig->runtime.mesh.vertexCount()) : 0; }
uint32_t fd_rig_triangle_count(const fd_rig* rig) { return rig ? static_cast<uint32_t>(rig->rig->runtime.mesh.triangleCount()) : 0; }

fd_status fd_rig_rest_positions(fd_rig* rig, float* positions, size_t count) {
    if (!rig || !positions) return fail(rig ? &rig->error : nullptr, FD_INVALID_ARGUMENT, "fd_rig_rest_positions: rig or positions is NULL");
    const auto& v = rig->rig->runtime.mesh.vertices;
    if (fd_status s = checkCount(&rig->error, "fd_rig_rest_positions", count, 3 * static_cast<size_t>(v.rows())); s != FD_OK) return s;
    for (Eigen::Index i = 0; i < v.rows(); ++i)
        for (int k = 0; k < 3; ++k) positions[3 * i + k] = static_cast<float>(v(i, k));
    return FD_OK;
}

fd_status fd_rig_triangles(fd_rig* rig, uint32_t* indices, size_t count) {
    if (!rig || !indices) return fail(rig ? &rig->error : nullptr, FD_INVALID_ARGUMENT, "fd_rig_triangles: rig or indices is NULL");
    const auto& f = rig->rig->runtime.mesh.triangles;
    if (fd_status s = checkCount(&rig->error, "fd_rig_triangles", count, 3 * static_cast<size_t>(f.rows())); s != FD_OK) return s;
    for (Eigen::Index i = 0; i < f.rows(); ++i)
        for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<uint32_t>(f(i, k));
    return FD_OK;
}

uint32_t fd_rig_feature_count(const fd_rig* rig) { return rig ? static_cast<uint32_t>(rig->rig->runtime.featureCount()) : 0; }

const char* fd_rig_feature_name(const fd_rig* rig, uint32_t feature) {
    return rig && feature < fd_rig_feature_count(rig) ? rig->rig->runtime.features[feature].name.c_str() : nullptr;
}

int32_t fd_rig_feature_vertex(const fd_rig* rig, uint32_t feature) {
    return rig && feature < fd_rig_feature_count(rig) ? rig->rig->runtime.features[feature].vertex : -1;
}

fd_status fd_rig_feature_rest(fd_rig* rig, double* positions, size_t count) {
    if (!rig || !positions) return fail(rig ? &rig->error : nullptr, FD_INVALID_ARGUMENT, "fd_rig_feature_rest: rig or positions is NULL");
    const auto& m = rig->rig->runtime.featureRest;
    if (fd_status s = checkCount(&rig->error, "fd_rig_feature_rest", count, 3 * static_cast<size_t>(m.rows())); s != FD_OK) return s;
    for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (int k = 0; k < 3; ++k) positions[3 * i + k] = m(i, k);
    return FD_OK;
}

uint32_t fd_rig_shape_count(const fd_rig* rig) { return rig ? static_cast<uint32_t>(rig->rig->runtime.blendshapes.shapeCount()) : 0; }

const char* fd_rig_shape_name(const fd_rig* rig, uint32_t shape) {
    return rig && shape < fd_rig_shape_count(rig) ? rig->rig->runtime.blendshapes.names[shape].c_str() : nullptr;
}

const char* fd_rig_default_method(const fd_rig* rig) { return rig ? fd::methodName(rig->rig->runtime.defaultMethod()) : nullptr; }

int fd_rig_supports(const fd_rig* rig, const char* method) {
    if (!rig || !method) return 0;
    const auto m = fd::parseMethod(method);
    return m && rig->rig->runtime.supports(*m) ? 1 : 0;
}

}  // extern "C"
