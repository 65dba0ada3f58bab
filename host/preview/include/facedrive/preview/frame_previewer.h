#pragma once
/// \file frame_previewer.h
/// One lit picture of a rig's mesh in a given pose, coloured as asked: the skin, the
/// displacement from rest or the error against a truth as heat maps with a legend, each
/// vertex tinted by its dominant feature (feature points as dots), or one feature's
/// weights. What `render` and `demo` draw with.

#include <memory>
#include <string>
#include <vector>

#include <facedrive/preview/preview_image.h>
#include <facedrive/preview/preview_renderer.h>
#include <facedrive/runtime/deformation_method.h>
#include <facedrive/runtime/rig_runtime.h>
#include <facedrive/standalone/gpu_evaluator.h>

namespace fd::preview {

enum class PreviewColoring { Skin, Displacement, Error, Cells, Weights };

struct PreviewSettings {
    int width = 800, height = 800;
    std::string view = "front";  ///< front, three-quarter, profile, back
    PreviewColoring coloring = PreviewColoring::Skin;
    int feature = -1;                              ///< Weights: the feature's index
    DeformationMethod weightsOf = kDefaultMethod;  ///< Weights: whose table (biharmonic, else PBW)
    std::string units;                             ///< for the legend
    std::vector<float> skinColors;                 ///< Skin: #V x 3 RGB per vertex (a texture's: vertex_texture.h); empty: a neutral skin
};

class FramePreviewer {
public:
    /// The camera frames `lower`..`upper` (the box every pose shown fits in).
    static Result<std::unique_ptr<FramePreviewer>> create(standalone::StandaloneDevice& device, const RigRuntime& rig, const PreviewSettings& settings,
                                                          const Eigen::Vector3f& lower, const Eigen::Vector3f& upper);

    /// The mesh at `positions` (#V x 3); `truth` the true pose for Error; `top` the value
    /// at the heat map's top (Displacement, Error).
    Result<RgbaImage> render(const std::vector<float>& positions, const std::vector<float>* truth = nullptr, float top = 1.0f);

private:
    FramePreviewer(const RigRuntime& rig, const PreviewSettings& settings) : m_rig(rig), m_settings(settings) {}
    const RigRuntime& m_rig;
    PreviewSettings m_settings;
    PreviewCamera m_camera;
    std::unique_ptr<PreviewRenderer> m_renderer;
    std::unique_ptr<standalone::GpuEvaluator> m_normals;  ///< the evaluator's normals shader, on each pose shown
    std::vector<float> m_fixedColors;                     ///< Skin, Cells, Weights
};

/// A contact sheet of skin-coloured frames (index, #V x 3 positions), three-quarter view,
/// `panel` pixels square each, labelled by frame: what `demo` writes as preview.png.
Result<void> writeSkinSheet(standalone::StandaloneDevice& device, const RigRuntime& rig, const std::vector<std::pair<int, std::vector<float>>>& frames,
                            const std::string& path, int panel);

/// Per-vertex distance between two #V x 3 poses.
std::vector<float> vertexDistances(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace fd::preview
