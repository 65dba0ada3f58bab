#include <facedrive/video/mesh_landmarks.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <facedrive/core/quoted_text.h>
#include <facedrive/preview/preview_colors.h>
#include <facedrive/preview/preview_renderer.h>
#include <facedrive/runtime/vertex_normals.h>

namespace fd::video {
namespace {

/// The nearest triangle the ray from `origin` along `direction` meets (Moller-Trumbore):
/// the point and the triangle, or triangle -1.
std::pair<Eigen::Vector3d, int> castRay(const Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
    double best = std::numeric_limits<double>::infinity();
    int hit = -1;
    for (int f = 0; f < mesh.triangleCount(); ++f) {
        const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)), b = mesh.vertices.row(mesh.triangles(f, 1)),
                              c = mesh.vertices.row(mesh.triangles(f, 2));
        const Eigen::Vector3d e1 = b - a, e2 = c - a, p = direction.cross(e2);
        const double det = e1.dot(p);
        if (std::abs(det) < 1e-300) continue;
        const Eigen::Vector3d s = origin - a;
        const double u = s.dot(p) / det;
        if (u < 0 || u > 1) continue;
        const Eigen::Vector3d q = s.cross(e1);
        const double v = direction.dot(q) / det;
        if (v < 0 || u + v > 1) continue;
        const double t = e2.dot(q) / det;
        if (t > 0 && t < best) best = t, hit = f;
    }
    return {origin + (std::isfinite(best) ? best : 0.0) * direction, hit};
}

/// The vertex nearest the ray (a point just off the silhouette: the jaw line's often are).
Eigen::Vector3d nearestToRay(const Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector3d point = origin;
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        const Eigen::Vector3d d = mesh.vertices.row(v).transpose() - origin;
        const double along = d.dot(direction), off = (d - along * direction).squaredNorm();
        if (along > 0 && off < best) best = off, point = mesh.vertices.row(v).transpose();
    }
    return point;
}

}  // namespace

Result<MeshLandmarks> findMeshLandmarks(standalone::StandaloneDevice& device, const Mesh& mesh, const MeshLandmarkOptions& options,
                                        const std::string& meshName) {
    const int nv = mesh.vertexCount();
    const Eigen::Vector3f lower = mesh.vertices.colwise().minCoeff().cast<float>(), upper = mesh.vertices.colwise().maxCoeff().cast<float>();
    const Eigen::Vector3f centre = 0.5f * (lower + upper);
    std::vector<float> colors = options.colors;
    if (colors.size() != static_cast<size_t>(3 * nv)) {
        colors.clear();
        for (int v = 0; v < nv; ++v) colors.insert(colors.end(), {preview::kSkin.x(), preview::kSkin.y(), preview::kSkin.z()});
    }
    auto renderer = preview::PreviewRenderer::create(device, options.size, options.size, mesh.triangles, nv);
    if (!renderer) return renderer.error();
    auto detector = FaceLandmarkDetector::create(options.modelPath);
    if (!detector) return detector.error();
    const VertexFanTable fans = buildVertexFanTable(mesh.triangles, nv);
    MeshLandmarks found;
    found.views = static_cast<int>(options.yawDegrees.size());
    std::vector<std::vector<Eigen::Vector3d>> hits(kFaceLandmarkCount);
    std::vector<float> positions(static_cast<size_t>(3 * nv)), normals(positions.size());
    GrayImage gray;
    for (size_t view = 0; view < options.yawDegrees.size(); ++view) {
        // The head turned about the vertical through its box's centre; the camera as `render --view front` frames it.
        const double a = options.yawDegrees[view] * std::numbers::pi / 180.0;
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
        for (int v = 0; v < nv; ++v) {
            const Eigen::Vector3d p = turn * (mesh.vertices.row(v).transpose() - centre.cast<double>()) + centre.cast<double>();
            for (int c = 0; c < 3; ++c) positions[3 * v + c] = static_cast<float>(p[c]);
        }
        computeVertexNormals(positions.data(), fans, nv, normals.data());
        const preview::PreviewCamera camera = preview::framedCamera("front", lower, upper, options.size, options.size);
        auto image = (*renderer)->render(positions.data(), normals.data(), colors.data(), camera, preview::kPreviewBackground);
        if (!image) return image.error();
        grayOf(image->pixels.data(), image->width, image->height, gray, 4);
        const std::optional<FaceLandmarks> points = (*detector)->detect(gray);
        if (!points) {
            if (view == 0)
                return makeOptionError(ErrorCode::InvalidInput, "landmarks",
                                       quote(meshName) +
                                           ": the face detector sees no face in a front render of the head (is +Y up and +Z out of the face?); "
                                           "give the landmarks' vertices instead");
            continue;
        }
        ++found.viewsWithFace;
        const Eigen::Matrix4d inverse = camera.viewProjection.cast<double>().inverse();
        const auto unproject = [&](double x, double y, double depth) {
            const Eigen::Vector4d p = inverse * Eigen::Vector4d(x, y, depth, 1.0);
            return Eigen::Vector3d(p.head<3>() / p.w());
        };
        for (int i = 0; i < kFaceLandmarkCount; ++i) {
            if (view > 0 && isContourLandmark(i)) continue;
            const double x = (*points)(i, 0) / image->width * 2.0 - 1.0, y = (*points)(i, 1) / image->height * 2.0 - 1.0;
            const Eigen::Vector3d nearPoint = unproject(x, y, 0.0), farPoint = unproject(x, y, 1.0);
            const Eigen::Vector3d origin = turn.transpose() * (nearPoint - centre.cast<double>()) + centre.cast<double>();
            const Eigen::Vector3d direction = turn.transpose() * (farPoint - nearPoint).normalized();
            const auto [point, triangle] = castRay(mesh, origin, direction);
            hits[i].push_back(triangle >= 0 ? point : nearestToRay(mesh, origin, direction));
        }
    }
    // Each landmark at the mean of the hits that agree with the front view's (a turned view's
    // ray may pass through the mouth or the eyes' holes to the far side), on the nearest
    // vertex not taken by another.
    const double agree = 0.03 * (upper - lower).cast<double>().norm();
    std::vector<bool> taken(static_cast<size_t>(nv), false);
    found.spread.assign(kFaceLandmarkCount, 0.0);
    for (int i = 0; i < kFaceLandmarkCount; ++i) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        int n = 0;
        for (const auto& h : hits[i])
            if ((h - hits[i].front()).norm() <= agree) mean += h, ++n;
        mean /= n;
        for (const auto& h : hits[i])
            if ((h - hits[i].front()).norm() <= agree) found.spread[i] = std::max(found.spread[i], (h - mean).norm());
        int vertex = -1;
        double best = std::numeric_limits<double>::infinity();
        for (int v = 0; v < nv; ++v) {
            const double d = (mesh.vertices.row(v).transpose() - mean).squaredNorm();
            if (!taken[v] && d < best) best = d, vertex = v;
        }
        taken[vertex] = true;
        found.features.push_back({faceLandmarkNames()[i], vertex});
    }
    return found;
}

}  // namespace fd::video
