// `facedrive render`: pictures of point caches through the Vulkan preview renderer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>

#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/preview/frame_previewer.h>
#include <facedrive/preview/preview_colors.h>
#include <facedrive/preview/preview_image.h>
#include <facedrive/preview/video_writer.h>
#include <facedrive/video/mesh_colors.h>
#include "commands.h"
#include "deformation_options.h"
#include "rig_input.h"

namespace fd::cli {
namespace {

namespace fs = std::filesystem;

struct RenderArgs {
    std::string rig, mesh, anim, out, truth, feature, video;
    std::vector<std::string> compare;
    std::string frames = "0";
    std::string size = "800x800";
    std::string view = "front";
    std::string color = "skin";
    std::string method = methodName(kDefaultMethod);
    double fps = 30.0;
    double maxValue = 0.0;  // 0: the 99th percentile of what is shown
    bool sheet = false;
    bool noLabels = false;
    std::string texture;       // --texture: a colour map through the glTF mesh's UVs
    double turnDegrees = 0.0;  // --turn: the head's peak yaw
};

/// --turn's yaw at frame k of `frames`, radians.
double headTurn(double degrees, int k, int frames) { return degrees * std::numbers::pi / 180.0 * std::sin(2.0 * std::numbers::pi * k / std::max(1, frames)); }

/// `pose` (#V x 3) turned by `yaw` about the vertical through `centre`.
std::vector<float> turnedPose(const std::vector<float>& pose, double yaw, const Eigen::Vector3f& centre) {
    const Eigen::Matrix3f R = Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitY()).toRotationMatrix();
    std::vector<float> out(pose.size());
    for (size_t v = 0; v < pose.size() / 3; ++v) {
        Eigen::Map<Eigen::Vector3f> to(&out[3 * v]);
        to = R * (Eigen::Map<const Eigen::Vector3f>(&pose[3 * v]) - centre) + centre;
    }
    return out;
}

/// A point cache shown in the pictures, checked against the rig.
struct Shown {
    std::string label;
    PointCache cache;
};

Result<std::vector<int>> parseFrames(const std::string& text, int available) {
    std::vector<int> frames;
    if (text == "all") {
        for (int k = 0; k < available; ++k) frames.push_back(k);
        return frames;
    }
    for (auto field : splitFields(text, ',')) {
        int k = -1;
        if (!parseInt(trim(field), k) || k < 0)
            return makeError(ErrorCode::InvalidInput, "--frames: " + quote(field) + " is not a frame number (0-based) or 'all'");
        if (k >= available)
            return makeError(ErrorCode::InvalidInput, "--frames: frame " + std::to_string(k) + ", the caches have " + std::to_string(available));
        frames.push_back(k);
    }
    return frames;
}

Result<PointCache> readCacheFor(const std::string& path, const RigRuntime& rig) {
    auto cache = readPointCache(path);
    if (!cache) return cache.error();
    if (cache->pointCount != rig.mesh.vertexCount())
        return makeError(ErrorCode::InvalidInput, path + ": " + std::to_string(cache->pointCount) + " points, the rig's mesh has " +
                                                      std::to_string(rig.mesh.vertexCount()) + " vertices");
    return cache;
}

int runRender(const RenderArgs& args) {
    int width = 0, height = 0;
    if (auto size = preview::parsePictureSize(args.size, "--size", width, height); !size) return reportError(size.error());
    if (args.anim.empty() && args.compare.empty()) return reportError(makeError(ErrorCode::InvalidInput, "give --anim or --compare"));
    const preview::PreviewColoring coloring = args.color == "displacement" ? preview::PreviewColoring::Displacement
                                              : args.color == "error"      ? preview::PreviewColoring::Error
                                              : args.color == "cells"      ? preview::PreviewColoring::Cells
                                              : args.color == "weights"    ? preview::PreviewColoring::Weights
                                                                           : preview::PreviewColoring::Skin;
    if (coloring == preview::PreviewColoring::Error && args.truth.empty())
        return reportError(makeError(ErrorCode::InvalidInput, "--color error needs --truth"));
    if (coloring == preview::PreviewColoring::Weights && args.feature.empty())
        return reportError(makeError(ErrorCode::InvalidInput, "--color weights needs --feature"));
    if (!args.video.empty())
        if (auto found = preview::ffmpegAvailable(); !found) return reportError(found.error());

    const DeformationMethod weightsOf = *parseMethod(args.method);  // CLI11 has checked the name
    std::vector<DeformationMethod> needs;                           // the tables beyond PBW's that the picture shows
    if (coloring == preview::PreviewColoring::Weights && weightsOf == DeformationMethod::Biharmonic) needs.push_back(weightsOf);
    const DeformationArgs defaults;
    auto loaded = loadRigInput(args.rig, args.mesh, defaults, needs);
    if (!loaded) return reportError(loaded.error());
    const RigFile* rigFile = &loaded->file;
    const RigRuntime* rig = &loaded->runtime;

    std::vector<Shown> shown;
    std::vector<std::string> paths = args.compare;
    if (!args.anim.empty()) paths.insert(paths.begin(), args.anim);
    for (const auto& path : paths) {
        auto cache = readCacheFor(path, *rig);
        if (!cache) return reportError(cache.error());
        shown.push_back({fs::path(path).stem().string(), std::move(*cache)});
    }
    int available = static_cast<int>(shown[0].cache.samples.size());
    for (const auto& s : shown) available = std::min(available, static_cast<int>(s.cache.samples.size()));
    PointCache truth;
    if (coloring == preview::PreviewColoring::Error) {
        auto t = readCacheFor(args.truth, *rig);
        if (!t) return reportError(t.error());
        truth = std::move(*t);
        available = std::min(available, static_cast<int>(truth.samples.size()));
    }
    auto frames = parseFrames(args.frames, available);
    if (!frames) return reportError(frames.error());

    preview::PreviewSettings settings;
    settings.width = width, settings.height = height, settings.view = args.view, settings.coloring = coloring;
    settings.units = rigFile->units;
    settings.weightsOf = weightsOf;
    if (!args.texture.empty()) {
        if (coloring != preview::PreviewColoring::Skin) return reportError(makeError(ErrorCode::InvalidInput, "--texture colours the skin (--color skin)"));
        auto colors = video::meshTextureColors(rigFile->meshPath, args.texture, rig->mesh.vertexCount());
        if (!colors) return reportError(colors.error());
        settings.skinColors = std::move(*colors);
    }
    if (coloring == preview::PreviewColoring::Weights && (settings.feature = rig->featureIndex(args.feature)) < 0)
        return reportError(makeError(ErrorCode::InvalidInput, "--feature: " + quote(args.feature) + " is not a feature of the rig"));

    // One box (the rest pose's: a method that explodes must not shrink the others) and
    // one heat-map top for every picture, so that they compare.
    const Eigen::Vector3f lower = rig->mesh.vertices.colwise().minCoeff().cast<float>(), upper = rig->mesh.vertices.colwise().maxCoeff().cast<float>();
    float top = static_cast<float>(args.maxValue);
    if (top <= 0 && (coloring == preview::PreviewColoring::Displacement || coloring == preview::PreviewColoring::Error)) {
        std::vector<float> values;
        for (const auto& s : shown)
            for (int k : *frames) {
                const auto d =
                    preview::vertexDistances(s.cache.samples[k], coloring == preview::PreviewColoring::Error ? truth.samples[k] : rig->tables.restPositions);
                values.insert(values.end(), d.begin(), d.end());
            }
        // The 99th percentile: a few wild vertices should not wash out the map.
        std::nth_element(values.begin(), values.begin() + values.size() * 99 / 100, values.end());
        top = values[values.size() * 99 / 100];
    }
    if (!(top > 0)) top = 1.0f;  // nothing moves: the zero colour everywhere, legend 0 to 1

    if (args.turnDegrees != 0 && shown.size() > 1) return reportError(makeError(ErrorCode::InvalidInput, "--turn turns one cache, not a comparison"));
    const Eigen::Vector3f centre = 0.5f * (lower + upper);
    auto device = standalone::StandaloneDevice::create();
    if (!device) return reportError(device.error());
    auto previewer = preview::FramePreviewer::create(**device, *rig, settings, lower, upper);
    if (!previewer) return reportError(previewer.error());
    std::error_code ec;
    fs::create_directories(args.out, ec);
    if (!fs::is_directory(args.out)) return reportError(makeError(ErrorCode::IoError, args.out + ": cannot create the output folder"));
    std::unique_ptr<preview::VideoWriter> video;
    std::vector<preview::RgbaImage> pictures;
    for (int k : *frames) {
        std::vector<preview::RgbaImage> panels;
        std::vector<std::string> labels;
        std::vector<float> turned;  // --turn's pose of the one cache shown
        if (args.turnDegrees != 0) turned = turnedPose(shown[0].cache.samples[k], headTurn(args.turnDegrees, k, available), centre);
        for (const auto& s : shown) {
            const std::vector<float>& pose = args.turnDegrees != 0 ? turned : s.cache.samples[k];
            auto panel = (*previewer)->render(pose, coloring == preview::PreviewColoring::Error ? &truth.samples[k] : nullptr, top);
            if (!panel) return reportError(panel.error());
            panels.push_back(std::move(*panel));
            labels.push_back(shown.size() > 1 ? s.label + " - frame " + std::to_string(k) : "frame " + std::to_string(k));
        }
        preview::RgbaImage picture =
            args.noLabels && panels.size() == 1 ? std::move(panels[0]) : preview::sideBySide(panels, labels, preview::kPreviewBackground);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", k);
        if (auto written = preview::writePng((fs::path(args.out) / name).string(), picture); !written) return reportError(written.error());
        if (!args.video.empty()) {
            if (!video) {
                auto opened = preview::VideoWriter::open(args.video, picture.width, picture.height, args.fps);
                if (!opened) return reportError(opened.error());
                video = std::move(*opened);
            }
            if (auto written = video->write(picture); !written) return reportError(written.error());
        }
        if (args.sheet) pictures.push_back(std::move(picture));
    }
    if (video)
        if (auto done = video->finish(); !done) return reportError(done.error());
    if (args.sheet) {
        const int columns = shown.size() > 1 ? 1 : static_cast<int>(std::ceil(std::sqrt(double(pictures.size()))));
        if (auto written = preview::writePng((fs::path(args.out) / "sheet.png").string(), preview::grid(pictures, columns, preview::kPreviewBackground));
            !written)
            return reportError(written.error());
    }
    std::printf("facedrive render: %zu frame(s) of %zu cache(s), %dx%d, %s view, %s, on %s -> %s%s%s\n", frames->size(), shown.size(), width, height,
                args.view.c_str(), args.color.c_str(), (*device)->deviceName().c_str(), args.out.c_str(), args.sheet ? " (and sheet.png)" : "",
                args.video.empty() ? "" : (", " + args.video).c_str());
    return 0;
}

}  // namespace

Command addRenderCommand(CLI::App& parent) {
    auto a = std::make_shared<RenderArgs>();
    CLI::App* app = parent.add_subcommand("render", "Render point caches of a rig's mesh to PNG (Vulkan, headless): skin, overlays, comparisons, video");
    addRigInputOptions(app, a->rig, a->mesh);
    app->add_option("--anim", a->anim, "A PC2 point cache of the rig's mesh");
    app->add_option("--compare", a->compare, "Further caches, shown side by side with --anim (labelled by file name)");
    app->add_option("--frames", a->frames, "0-based frames, comma-separated, or all")->capture_default_str();
    app->add_option("--out", a->out, "Folder for frame_NNNN.png (created if needed)")->required();
    app->add_option("--size", a->size, "WIDTHxHEIGHT of one panel")->capture_default_str();
    app->add_option("--view", a->view, "Camera side")->check(CLI::IsMember({"front", "three-quarter", "profile", "back"}))->capture_default_str();
    app->add_option("--color", a->color, "skin, displacement (heat map from rest), error (against --truth), cells (dominant feature), weights (of --feature)")
        ->check(CLI::IsMember({"skin", "displacement", "error", "cells", "weights"}))
        ->capture_default_str();
    app->add_option("--max", a->maxValue, "Value at the top of the heat map, in the rig's units (default: the 99th percentile shown)")
        ->check(CLI::NonNegativeNumber);
    app->add_option("--truth", a->truth, "The true point cache, for --color error");
    app->add_option("--feature", a->feature, "Feature name, for --color weights");
    app->add_option("--method", a->method, "Whose weights --color weights shows: biharmonic, or the PBW weights of the others")
        ->check(CLI::IsMember(methodNames()))
        ->capture_default_str();
    app->add_option("--texture", a->texture, "Colour the skin with this colour map (PNG, JPEG) through the rig's glTF mesh's UVs (TEXCOORD_0)");
    app->add_flag("--no-labels", a->noLabels, "Frames without their labels (a video for facedrive track)");
    app->add_option("--turn", a->turnDegrees,
                    "Turn the head about its vertical axis, DEGREES * sin(2 pi frame / frames): one swing each way over the cache (a video with head motion)");
    app->add_flag("--sheet", a->sheet, "Also write sheet.png: every frame in one contact sheet");
    app->add_option("--video", a->video, "Also encode the frames to this MP4 file with ffmpeg (apt package ffmpeg)");
    app->add_option("--fps", a->fps, "Frame rate of --video")->check(CLI::PositiveNumber)->capture_default_str();
    return {app, [a] { return runRender(*a); }};
}

}  // namespace fd::cli
