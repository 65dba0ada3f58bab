// `facedrive track`: a video's 68 facial landmarks per frame, as a landmark file.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include <facedrive/core/quoted_text.h>
#include <facedrive/io/animation.h>
#include <facedrive/preview/preview_image.h>
#include <facedrive/preview/video_writer.h>
#include <facedrive/video/landmark_tracking.h>
#include "commands.h"
#include "json_text.h"
#include "video_input.h"

namespace fd::cli {
namespace {

struct TrackArgs {
    std::string video, out, preview;
    double fov = 0.0;
    double fps = 0.0;
    bool quiet = false, json = false;
};

constexpr int kSheetPanels = 12;

/// The frame with its points drawn (the jaw line's in yellow), as RGBA.
preview::RgbaImage annotated(const video::VideoFrame& frame, const video::FaceLandmarks* points) {
    preview::RgbaImage image;
    image.width = frame.width, image.height = frame.height;
    image.pixels.resize(static_cast<size_t>(4) * frame.width * frame.height);
    for (size_t i = 0; i < image.pixels.size() / 4; ++i) {
        for (int c = 0; c < 3; ++c) image.pixels[4 * i + c] = frame.rgb[3 * i + c];
        image.pixels[4 * i + 3] = 255;
    }
    if (points) {
        const float r = std::max(1.5f, frame.width / 320.0f);
        for (int i = 0; i < kFaceLandmarkCount; ++i)
            preview::fillDisc(image, static_cast<float>((*points)(i, 0)), static_cast<float>((*points)(i, 1)), r,
                              isContourLandmark(i) ? preview::Rgb(1.0f, 0.85f, 0.1f) : preview::Rgb(0.1f, 1.0f, 0.3f));
    } else {
        preview::drawText(image, 8, 8, "NO FACE", preview::Rgb(1.0f, 0.3f, 0.3f));
    }
    return image;
}

/// Every `step`-th pixel: a panel of the contact sheet.
preview::RgbaImage shrunk(const preview::RgbaImage& image, int step) {
    preview::RgbaImage small;
    small.width = image.width / step, small.height = image.height / step;
    small.pixels.resize(static_cast<size_t>(4) * small.width * small.height);
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x)
            std::copy_n(&image.pixels[4 * (static_cast<size_t>(y) * step * image.width + static_cast<size_t>(x) * step)], 4,
                        &small.pixels[4 * (static_cast<size_t>(y) * small.width + x)]);
    return small;
}

int runTrack(const TrackArgs& args) {
    const bool chatty = !args.quiet && !args.json;
    const bool sheet = !args.preview.empty() && hasExtension(args.preview, ".png");
    if (!args.preview.empty() && !sheet && !hasExtension(args.preview, ".mp4"))
        return reportError(makeError(ErrorCode::InvalidInput, "--preview: " + quote(args.preview) + " is neither a .png contact sheet nor an .mp4 video"));
    if (!args.preview.empty() && !sheet)
        if (auto ffmpeg = preview::ffmpegAvailable(); !ffmpeg) return reportError(ffmpeg.error());
    video::TrackingOptions options;
    options.fovDegrees = args.fov;
    options.folderRateHz = args.fps;
    // The preview: the annotated frames into a video, or a dozen of them spread over the take.
    std::unique_ptr<preview::VideoWriter> writer;
    std::vector<preview::RgbaImage> panels;
    long expected = 0;
    double rateHz = 30.0;  // the preview video's: the source's
    video::TrackedFrameSink sink;
    if (!args.preview.empty())
        sink = [&](const video::VideoFrame& frame, const video::FaceLandmarks* points) -> Result<void> {
            if (sheet) {
                const long step = std::max(1L, expected / kSheetPanels);
                if (frame.index % step != 0 || static_cast<int>(panels.size()) >= kSheetPanels) return {};
                panels.push_back(preview::sideBySide({shrunk(annotated(frame, points), std::max(1, frame.width / 320))},
                                                     {"frame " + std::to_string(frame.index)}, preview::Rgb(0.1f, 0.1f, 0.1f)));
                return {};
            }
            if (!writer) {
                auto opened = preview::VideoWriter::open(args.preview, frame.width & ~1, frame.height & ~1, rateHz);
                if (!opened) return opened.error();
                writer = std::move(*opened);
            }
            preview::RgbaImage image = annotated(frame, points);
            if ((image.width | image.height) & 1) {  // H.264 wants even sides
                preview::RgbaImage even = preview::blankImage(image.width & ~1, image.height & ~1, preview::Rgb(0, 0, 0));
                preview::blit(even, image, 0, 0);
                image = std::move(even);
            }
            return writer->write(image);
        };
    const bool terminal = chatty && ::isatty(STDERR_FILENO);
    {  // the frame count for the sheet's spacing, before the first frame
        auto source = video::VideoSource::open(args.video, args.fps);
        if (!source) return reportError(source.error());
        expected = (*source)->frameCountHint();
        if ((*source)->rateHz() > 0) rateHz = (*source)->rateHz();
    }
    video::TrackingReport report;
    auto track = video::trackVideo(args.video, options, &report, sink, terminal ? trackingBar() : video::TrackingProgress());
    if (terminal) std::fprintf(stderr, "\n");
    if (!track) return reportError(track.error());
    if (writer)
        if (auto done = writer->finish(); !done) return reportError(done.error());
    if (sheet)
        if (auto written = preview::writePng(args.preview, preview::grid(panels, 4, preview::Rgb(0.1f, 0.1f, 0.1f))); !written)
            return reportError(written.error());
    if (auto written = writeLandmarkCsv(*track, args.out); !written) return reportError(written.error());
    if (report.corruptPackets > 0 && !args.quiet) reportWarning(args.video + ": " + std::to_string(report.corruptPackets) + " corrupt packet(s) skipped");
    const double fps = report.frames / std::max(report.seconds, 1e-9);
    if (args.json) {
        std::printf(
            "{\"frames\": %d, \"without_face\": %d, \"detections\": %d, \"corrupt_packets\": %d, \"seconds\": %.4f, \"frames_per_second\": %.3f, "
            "\"width\": %d, \"height\": %d, \"rate_hz\": %.6g}\n",
            report.frames, report.withoutFace, report.detections, report.corruptPackets, report.seconds, fps, track->width, track->height, track->rateHz);
    } else if (chatty) {
        std::printf("facedrive track: %s (%s)\n", printable(args.video).c_str(), report.description.c_str());
        std::printf("  frames:     %d, %d without a face (missing samples), the detector run on %d\n", report.frames, report.withoutFace, report.detections);
        std::printf("  speed:      %.2f s, %.1f frames/s (decoding and tracking)\n", report.seconds, fps);
        std::printf("wrote %s%s%s\n", printable(args.out).c_str(), args.preview.empty() ? "" : " and ", printable(args.preview).c_str());
    }
    return 0;
}

}  // namespace

Command addTrackCommand(CLI::App& parent) {
    auto a = std::make_shared<TrackArgs>();
    CLI::App* app = parent.add_subcommand("track", "Track a video's 68 facial landmarks (dlib) into a landmark file, for rig --video and animate");
    app->add_option("video", a->video, "A video file (any FFmpeg reads) or a folder of PNG/JPEG frames")->required();
    app->add_option("--out", a->out, "Landmark file to write (.csv: 68 named points per frame, pixels)")->required();
    app->add_option("--preview", a->preview, "Also write the frames with the points drawn: a .png contact sheet of 12 frames or an .mp4 of them all");
    app->add_option("--fov", a->fov, "The camera's vertical field of view in degrees, recorded in the file (facedrive's renders: 28.65)")
        ->check(CLI::Range(1.0, 170.0));
    app->add_option("--fps", a->fps, "A folder of frames' rate (default 30)")->check(CLI::PositiveNumber);
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    app->add_flag("--json", a->json, "Print the summary as JSON");
    return {app, [a] { return runTrack(*a); }};
}

}  // namespace fd::cli
