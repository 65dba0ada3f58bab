#include <facedrive/preview/frame_previewer.h>

#include <cmath>

#include <facedrive/preview/preview_colors.h>

namespace fd::preview {

std::vector<float> vertexDistances(const std::vector<float>& a, const std::vector<float>& b) {
    std::vector<float> d(a.size() / 3);
    for (size_t v = 0; v < d.size(); ++v)
        d[v] = std::sqrt((a[3 * v] - b[3 * v]) * (a[3 * v] - b[3 * v]) + (a[3 * v + 1] - b[3 * v + 1]) * (a[3 * v + 1] - b[3 * v + 1]) +
                         (a[3 * v + 2] - b[3 * v + 2]) * (a[3 * v + 2] - b[3 * v + 2]));
    return d;
}

Result<std::unique_ptr<FramePreviewer>> FramePreviewer::create(standalone::StandaloneDevice& device, const RigRuntime& rig, const PreviewSettings& settings,
                                                               const Eigen::Vector3f& lower, const Eigen::Vector3f& upper) {
    std::unique_ptr<FramePreviewer> p(new FramePreviewer(rig, settings));
    auto renderer = PreviewRenderer::create(device, settings.width, settings.height, rig.mesh.triangles, rig.mesh.vertexCount());
    if (!renderer) return renderer.error();
    p->m_renderer = std::move(*renderer);
    auto normals = standalone::GpuEvaluator::create(device, rig.tables);
    if (!normals) return normals.error();
    p->m_normals = std::move(*normals);
    p->m_camera = framedCamera(settings.view, lower, upper, settings.width, settings.height);
    const int nv = rig.mesh.vertexCount();
    if (settings.coloring == PreviewColoring::Skin && !settings.skinColors.empty()) {
        if (settings.skinColors.size() != static_cast<size_t>(3 * nv)) return makeError(ErrorCode::InvalidInput, "the skin's colours are not one per vertex");
        p->m_fixedColors = settings.skinColors;
    } else if (settings.coloring == PreviewColoring::Skin) {
        for (int v = 0; v < nv; ++v) p->m_fixedColors.insert(p->m_fixedColors.end(), {kSkin.x(), kSkin.y(), kSkin.z()});
    }
    if (settings.coloring == PreviewColoring::Cells) {
        for (int v = 0; v < nv; ++v) {
            const Rgb c = cellColor(rig.tables.pbwFeature[3 * static_cast<size_t>(v)]);  // PBW's slot 0: the geodesic cell
            p->m_fixedColors.insert(p->m_fixedColors.end(), {c.x(), c.y(), c.z()});
        }
    }
    if (settings.coloring == PreviewColoring::Weights) {
        std::vector<float> w(static_cast<size_t>(nv), 0.0f);
        const bool biharmonic = settings.weightsOf == DeformationMethod::Biharmonic;
        if (biharmonic && rig.tables.biharmonicWeight.empty()) return makeError(ErrorCode::Unsupported, "the rig was built without biharmonic weights");
        const int k = biharmonic ? kBiharmonicWeightsPerVertex : 3;
        const auto& feature = biharmonic ? rig.tables.biharmonicFeature : rig.tables.pbwFeature;
        for (int v = 0; v < nv; ++v)
            for (int j = 0; j < k; ++j)
                if (feature[static_cast<size_t>(v) * k + j] == settings.feature)
                    w[v] += biharmonic ? rig.tables.biharmonicWeight[static_cast<size_t>(v) * k + j] : rig.tables.pbwWeight[static_cast<size_t>(v) * k + j];
        for (float& x : w) x = std::max(0.0f, x);  // the small negative lobes of biharmonic weights show as 0
        p->m_fixedColors = heatColors(w, 1.0f);
    }
    return p;
}

Result<RgbaImage> FramePreviewer::render(const std::vector<float>& positions, const std::vector<float>* truth, float top) {
    std::vector<float> normals(positions.size());
    if (auto done = m_normals->normalsOf(positions.data(), normals.data()); !done) return done.error();
    std::vector<float> heat;  // the overlays that change with the pose
    if (m_settings.coloring == PreviewColoring::Displacement) heat = heatColors(vertexDistances(positions, m_rig.tables.restPositions), top);
    if (m_settings.coloring == PreviewColoring::Error) {
        if (!truth) return makeError(ErrorCode::InvalidInput, "the error overlay needs the true pose");
        heat = heatColors(vertexDistances(positions, *truth), top);
    }
    const std::vector<float>& colors = heat.empty() ? m_fixedColors : heat;
    auto image = m_renderer->render(positions.data(), normals.data(), colors.data(), m_camera, kPreviewBackground);
    if (!image) return image.error();
    if (m_settings.coloring == PreviewColoring::Cells)  // feature points facing the camera, as dots
        for (const FeaturePoint& f : m_rig.features) {
            const Eigen::Vector3f p(positions[3 * f.vertex], positions[3 * f.vertex + 1], positions[3 * f.vertex + 2]);
            const Eigen::Vector3f n(normals[3 * f.vertex], normals[3 * f.vertex + 1], normals[3 * f.vertex + 2]);
            if (n.dot((m_camera.eye - p).normalized()) < 0.1f) continue;
            const Eigen::Vector4f clip = m_camera.viewProjection * p.homogeneous();
            const float x = (clip.x() / clip.w() * 0.5f + 0.5f) * image->width, y = (clip.y() / clip.w() * 0.5f + 0.5f) * image->height;
            const float r = std::max(2.5f, image->width / 200.0f);
            fillDisc(*image, x, y, r + 1.5f, Rgb(1, 1, 1));
            fillDisc(*image, x, y, r, Rgb(0.05f, 0.05f, 0.05f));
        }
    if (m_settings.coloring == PreviewColoring::Displacement || m_settings.coloring == PreviewColoring::Error) drawLegend(*image, top, m_settings.units);
    if (m_settings.coloring == PreviewColoring::Weights) drawLegend(*image, 1.0f, "");
    return image;
}

Result<void> writeSkinSheet(standalone::StandaloneDevice& device, const RigRuntime& rig, const std::vector<std::pair<int, std::vector<float>>>& frames,
                            const std::string& path, int panel) {
    PreviewSettings settings;
    settings.width = settings.height = panel;
    settings.view = "three-quarter";
    const Eigen::Vector3f lower = rig.mesh.vertices.colwise().minCoeff().cast<float>(), upper = rig.mesh.vertices.colwise().maxCoeff().cast<float>();
    auto previewer = FramePreviewer::create(device, rig, settings, lower, upper);
    if (!previewer) return previewer.error();
    std::vector<RgbaImage> pictures;
    for (const auto& [index, positions] : frames) {
        auto image = (*previewer)->render(positions);
        if (!image) return image.error();
        pictures.push_back(sideBySide({*image}, {"frame " + std::to_string(index)}, kPreviewBackground));
    }
    return writePng(path, grid(pictures, static_cast<int>(std::ceil(std::sqrt(double(pictures.size())))), kPreviewBackground));
}

}  // namespace fd::preview
