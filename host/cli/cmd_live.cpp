// `facedrive live`: markers in over OSC (facedrive's live protocol), or a camera's or a
// video's frames tracked and lifted (--video), the face deformed as each frame arrives,
// recorded into a PC2 one sample per applied frame; a report of what came, what was
// applied and how long it took.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include <omp.h>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/marker_filters.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/core/text_parse.h>
#include <facedrive/io/animation.h>
#include <facedrive/io/point_cache_recording.h>
#include <facedrive/live/latency_samples.h>
#include <facedrive/live/live_session.h>
#include <facedrive/live/osc_weights.h>
#include <facedrive/live/udp_socket.h>
#include <facedrive/preview/preview_colors.h>
#include <facedrive/preview/preview_image.h>
#include <facedrive/standalone/gpu_evaluator.h>
#include <facedrive/toolkit/peak_memory.h>
#include <facedrive/video/video_capture.h>
#include <facedrive/window/face_window.h>
#include "backend.h"
#include "commands.h"
#include "deformation_options.h"
#include "json_text.h"
#include "live_video.h"
#include "rig_input.h"
#include "stop_signal.h"

namespace fd::cli {
namespace {

struct LiveArgs {
    std::string rig, mesh, listen, video, out, sendWeights;
    int frames = 0;       // 0: until stopped
    double timeout = 10;  // seconds without data
    int maxBacklog = 8;   // datagrams waiting at once that are all applied
    std::string backend = "cpu";
    std::string method;  // empty: the rig's default
    double alpha = -1.0;
    DeformationArgs deformation;
    std::string neutral, labelMap;
    std::string oneEuro;  // MIN_CUTOFF,BETA[,D_CUTOFF]
    double rate = 0;      // 0: a marker tracker's 60, or the video's own
    int threads = 0;      // 0: the evaluator chooses (CpuEvaluator's rule)
    bool json = false, quiet = false, strict = false;
    bool window = false;
    std::string windowSize = "720x720", windowCapture;
};

using Clock = std::chrono::steady_clock;

/// How often a recording's header is rewritten and its data synced: a crash loses at most this much of the take.
constexpr int kRecordingFlushMs = 500;

/// --one-euro MIN_CUTOFF,BETA[,D_CUTOFF].
Result<OneEuroParameters> parseOneEuro(const std::string& text) {
    std::vector<double> values;
    for (auto field : splitFields(text, ',')) {
        double v = 0;
        if (!parseDouble(trim(field), v) || !(v >= 0) || !std::isfinite(v))
            return makeError(ErrorCode::InvalidInput, "--one-euro: " + quote(field) + " is not a non-negative number");
        values.push_back(v);
    }
    if (values.size() < 2 || values.size() > 3 || values[0] <= 0 || (values.size() == 3 && values[2] <= 0))
        return makeError(ErrorCode::InvalidInput, "--one-euro takes MIN_CUTOFF_HZ,BETA[,DERIVATIVE_CUTOFF_HZ], the cutoffs above 0");
    return OneEuroParameters{values[0], values[1], values.size() == 3 ? values[2] : 1.0};
}

/// --window: the face in a window of its own, drawn from the GPU runtime's vertex buffer,
/// skin-coloured and framed from the front as `render` frames the rest pose.
Result<std::unique_ptr<window::FaceWindow>> openWindow(const LiveArgs& args, const RigRuntime& rig, live::LatencySamples& latencies) {
    window::FaceWindowOptions options;
    if (auto size = preview::parsePictureSize(args.windowSize, "--window-size", options.width, options.height); !size) return size.error();
    options.title = "facedrive live";
    options.readBack = !args.windowCapture.empty();
    options.onVerticesWritten = [&latencies](double ms) { latencies.add(ms); };
    const Eigen::Vector3f lower = rig.mesh.vertices.colwise().minCoeff().cast<float>(), upper = rig.mesh.vertices.colwise().maxCoeff().cast<float>();
    std::vector<float> colors;
    for (int v = 0; v < rig.mesh.vertexCount(); ++v) colors.insert(colors.end(), {preview::kSkin.x(), preview::kSkin.y(), preview::kSkin.z()});
    return window::FaceWindow::create(rig.tables, rig.mesh.triangles, colors, preview::framedCamera("front", lower, upper, options.width, options.height),
                                      preview::kPreviewBackground, options);
}

int runLive(const LiveArgs& args) {
    if (args.listen.empty() == args.video.empty())
        return reportError(makeError(ErrorCode::InvalidInput, "live takes markers over OSC (--listen) or a camera or video (--video): one of them"));
    if (!args.windowCapture.empty() && !args.window) return reportError(makeError(ErrorCode::InvalidInput, "--window-capture needs --window"));
    if (!args.windowCapture.empty() && !hasExtension(args.windowCapture, ".png"))
        return reportError(makeError(ErrorCode::InvalidInput, "--window-capture: the window is captured as a .png"));
    const MethodChoice choice = methodChoice(args.method);  // CLI11 has checked the name
    auto loaded = loadRigInput(args.rig, args.mesh, args.deformation, {choice.toBuild()});
    if (!loaded) return reportError(loaded.error());
    const RigRuntime& rig = loaded->runtime;
    const DeformationMethod method = choice.resolve(rig);
    CapturePlanOptions options = capturePlanOptions(args.deformation);
    if (!args.labelMap.empty()) {
        auto map = readLabelMap(args.labelMap);
        if (!map) return reportError(map.error());
        options.labelMap = std::move(*map);
    }
    if (!args.oneEuro.empty()) {
        auto filter = parseOneEuro(args.oneEuro);
        if (!filter) return reportError(filter.error());
        options.oneEuro = *filter;
    }
    options.streamRateHz = args.rate > 0 ? args.rate : 60;
    std::optional<LiveVideo> video;    // --video: the frames' lifted landmarks, in the rig's space (as animate takes a video)
    std::optional<MarkerSet> neutral;  // the neutral frame from a capture of its own
    if (!args.video.empty()) {
        auto opened = LiveVideo::open(args.video, rig, args.deformation);
        if (!opened) return reportError(opened.error());
        video.emplace(std::move(*opened));
        video::planForVideo(options, loaded->file);
        neutral = restFeatures(rig, loaded->file.units);
        if (!(args.rate > 0)) options.streamRateHz = video->rateHz();
    }
    options.solve.method = method;
    options.solve.alpha = args.alpha >= 0.0 ? args.alpha : loaded->file.alpha.value_or(0.5);
    auto plan = CapturePlan::create(rig, loaded->file, std::move(options));
    if (!plan) return reportError(plan.error());
    if (video && !args.neutral.empty())
        return reportError(makeError(ErrorCode::InvalidInput, "--neutral: a video's neutral face is its first frame with a face (start neutral)"));
    if (!args.neutral.empty()) {
        auto capture = readMocap(args.neutral);
        if (!capture) return reportError(capture.error());
        neutral = std::move(*capture);
    }
    auto capture = plan->live(neutral ? &*neutral : nullptr, args.neutral);
    if (!capture) return reportError(capture.error());
    live::LiveSession session(std::move(*capture), plan->solver(), args.maxBacklog);
    if (args.threads > 0) omp_set_num_threads(args.threads);
    auto backend = standalone::makeEvaluatorBackend(args.backend, rig.tables);
    if (!backend) return reportError(backend.error());
    std::optional<live::UdpReceiver> receiver;
    if (!video) {
        auto address = live::parseUdpUrl(args.listen, "--listen");
        if (!address) return reportError(address.error());
        auto bound = live::UdpReceiver::bind(*address);
        if (!bound) return reportError(bound.error());
        receiver.emplace(std::move(*bound));
    }
    std::optional<live::UdpSender> weightsSender;  // --send-weights
    std::optional<live::WeightsEncoder> weightsEncoder;
    if (!args.sendWeights.empty()) {
        if (!usesBlendshapes(method))
            return reportError(makeError(ErrorCode::InvalidInput, "--send-weights: method " + std::string(methodName(method)) +
                                                                      " solves no blendshape weights (use --method blendshapes or blendshapes-only)"));
        auto to = live::parseUdpUrl(args.sendWeights, "--send-weights");
        if (!to) return reportError(to.error());
        auto sender = live::UdpSender::connect(*to);
        if (!sender) return reportError(sender.error());
        auto encoder = live::WeightsEncoder::create(rig.blendshapes.names);
        if (!encoder) return reportError(encoder.error());
        weightsSender.emplace(std::move(*sender));
        weightsEncoder.emplace(std::move(*encoder));
    }
    long weightsSent = 0, weightsUnsent = 0;
    std::optional<PointCacheRecording> out;
    std::string recordingError;  // the write that stopped the recording; deforming goes on
    if (!args.out.empty() && !hasExtension(args.out, ".pc2")) return reportError(makeError(ErrorCode::InvalidInput, "--out: live records a .pc2 point cache"));
    live::LatencySamples windowLatencies;
    std::unique_ptr<window::FaceWindow> window;
    if (args.window) {
        auto opened = openWindow(args, rig, windowLatencies);
        if (!opened) return reportError(opened.error());
        window = std::move(*opened);
    }
    // On Vulkan the vertices are written when the device's timestamp says (where it
    // calibrates against the host's clock), not when the read-back is done.
    auto* onDevice = dynamic_cast<standalone::GpuEvaluator*>(backend->evaluator.get());
    if (onDevice)
        if (auto timed = onDevice->timeVertexWrites(); !timed) return reportError(timed.error());
    // The recording last: whatever failed before it left no file behind.
    if (!args.out.empty()) {
        if (!hasExtension(args.out, ".pc2")) return reportError(makeError(ErrorCode::InvalidInput, "--out: live records a .pc2 point cache"));
        auto recording = PointCacheRecording::open(args.out, rig.mesh.vertexCount(), kRecordingFlushMs / 1000.0);
        if (!recording) return reportError(recording.error());
        out.emplace(std::move(*recording));
    }
    watchStopSignals();
    const bool chatty = !args.quiet && !args.json;
    if (!args.quiet)  // on stderr: with --json, stdout holds the summary alone
        std::cerr << "facedrive live: "
                  << (video ? "reading " + printable(args.video) + " (" + video->description() + ")" : "listening on " + live::udpUrl(receiver->boundAddress()))
                  << ", " << rig.mesh.vertexCount() << " vertices, " << rig.featureCount() << " features, method " << methodName(method) << ", "
                  << backend->evaluator->description() << (window ? ", a window on " + window->deviceName() : std::string())
                  << (out ? ", recording to " + printable(args.out) + " (flushed every " + std::to_string(kRecordingFlushMs) + " ms)" : std::string())
                  << std::endl;

    // Everything the loop touches is made here: a frame allocates nothing.
    std::vector<float> positions(3 * static_cast<size_t>(rig.mesh.vertexCount()));
    live::LatencySamples latencies;
    FrameParams lastPose = session.params();  // what the window shows, kept apart from frames the chain rejects
    auto lastData = Clock::now();
    std::optional<std::string> backendError, windowError;  // a device that failed mid-take, and what it said
    std::optional<int32_t> cpuFromFrame;                   // the frame number from which the CPU deformed instead
    bool silent = false;
    std::string stopped = "signal";
    // What an applied frame is given: its vertices, the recording, the weights, the window.
    // True when the take is done (--frames).
    const auto deliver = [&](Clock::time_point arrival) -> Result<bool> {
        if (auto done = backend->evaluator->evaluate(session.params(), positions.data(), nullptr); !done) {
            // The device is gone: this frame and every next one on the CPU, said once; the
            // recording goes on without a gap.
            if (!standalone::isDeviceFailure(done.error()) || backendError) return done.error();
            backendError = done.error().message, cpuFromFrame = session.lastAppliedNumber();
            reportWarning("frame " + std::to_string(*cpuFromFrame) + ": " + *backendError + ": deforming on the CPU from this frame on");
            auto cpu = standalone::makeEvaluatorBackend("cpu", rig.tables);
            if (!cpu) return cpu.error();
            backend = std::move(cpu);
            onDevice = nullptr;
            if (auto again = backend->evaluator->evaluate(session.params(), positions.data(), nullptr); !again) return again.error();
        }
        const auto written = onDevice && onDevice->verticesWritten() ? *onDevice->verticesWritten() : Clock::now();
        latencies.add(std::chrono::duration<double, std::milli>(written - arrival).count());
        if (out && recordingError.empty())
            if (auto recorded = out->write(positions.data()); !recorded) {
                recordingError = recorded.error().message;
                if (args.strict) return recorded.error();
                reportWarning(recordingError + "; deforming goes on (--strict stops)");
            }
        if (weightsSender) {  // after the vertices: a refused datagram (nobody listening yet) is counted, not fatal
            if (weightsSender->send(weightsEncoder->encode(session.lastAppliedNumber(), session.params().weights)).ok()) ++weightsSent;
            else ++weightsUnsent;
        }
        if (window) {
            if (auto drawn = window->draw(session.params(), arrival); !drawn) {
                if (!standalone::isDeviceFailure(drawn.error())) return drawn.error();
                windowError = drawn.error().message;  // the window's device is gone: deforming and recording go on without it
                reportWarning("frame " + std::to_string(session.lastAppliedNumber()) + ": the window's " + *windowError + ": closed; live goes on");
                window.reset();
            } else {
                lastPose = session.params();  // same sizes: a copy without allocation
            }
        }
        if (args.frames > 0 && session.counts().applied >= args.frames) {
            stopped = "frames";
            return true;
        }
        return false;
    };
    MarkerFrame videoFrame;  // --video: reused frame to frame
    while (true) {
        if (stopRequested()) break;
        if (window && window->pollClosed()) {
            stopped = "window closed";
            break;
        }
        if (video) {  // each frame as the camera (or the paced file) gives it
            Clock::time_point arrival;
            auto got = video->next(videoFrame, arrival);
            if (!got) return reportError(got.error());
            if (!*got) {
                stopped = "end of video";
                break;
            }
            if (session.acceptFrame(videoFrame) != live::Outcome::Applied) continue;
            auto finished = deliver(arrival);
            if (!finished) return reportError(finished.error());
            if (*finished) break;
            continue;
        }
        auto got = receiver->receive(5);
        if (!got) return reportError(got.error());
        const auto arrival = Clock::now();
        if (!*got) {
            const double quiet = std::chrono::duration<double>(arrival - lastData).count();
            if (quiet > args.timeout) {
                stopped = "timeout";
                break;
            }
            if (quiet > 1.0 && !silent && session.counts().applied > 0) {
                silent = true;
                if (chatty) std::cout << "no markers for 1 s: keeping the last pose" << std::endl;
            }
            continue;
        }
        lastData = arrival;
        silent = false;
        // This datagram and what already waits behind it: all in order, or, where more wait
        // than --max-backlog, the newest frame alone.
        const auto waiting = [&]() -> std::optional<std::span<const uint8_t>> {
            auto more = receiver->receive(0);
            return more && *more ? std::optional<std::span<const uint8_t>>(**more) : std::nullopt;  // an error: the next receive reports it
        };
        session.receive(**got, waiting);
        bool finished = false;
        while (const std::optional<live::Outcome> outcome = session.acceptNext()) {
            if (*outcome != live::Outcome::Applied) continue;
            auto done = deliver(arrival);
            if (!done) return reportError(done.error());
            if ((finished = *done)) break;
        }
        if (finished) break;
    }
    if (out && recordingError.empty())
        if (auto finished = out->finish(); !finished) return reportError(finished.error());
    if (window && !args.windowCapture.empty()) {  // the last pose once more, read back from the swapchain
        if (session.counts().applied == 0) return reportError(makeError(ErrorCode::InvalidInput, "--window-capture: no frame was applied, nothing to capture"));
        auto shown = window->drawAndReadBack(lastPose, Clock::now());
        if (!shown) return reportError(shown.error());
        if (auto written = preview::writePng(args.windowCapture, *shown); !written) return reportError(written.error());
    }
    if (window)
        if (auto finished = window->finish(); !finished) return reportError(finished.error());
    const double p50 = latencies.percentile(0.5), p99 = latencies.percentile(0.99);
    const double w50 = windowLatencies.percentile(0.5), w99 = windowLatencies.percentile(0.99);
    const live::LiveCounts& c = session.counts();
    const LiveCleaningCounts cleaned = session.cleaning();
    const CleaningOptions& cleaning = plan->options().clean;
    const char* latencyClock = onDevice && onDevice->verticesWritten() ? "calibrated device timestamps" : "host";  // as the last frame was timed
    const std::string windowClock = window ? (window->calibratedLatency() ? "calibrated device timestamps" : "host to submission + device timestamps") : "";
    if (args.json) {
        std::printf(
            "{\"received\":%ld,\"applied\":%ld,\"dropped\":%ld,\"duplicated\":%ld,\"malformed\":%ld,\"skipped_messages\":%ld,"
            "\"unknown_labels\":%ld,\"held_samples\":%ld,\"held_pose_frames\":%ld,\"waiting_for_neutral\":%ld,\"rejected\":%ld,\"latency_ms_p50\":%.4f,"
            "\"latency_ms_p99\":%.4f,\"latency_clock\":\"%s\",\"stopped\":\"%s\",\"backend\":%s,\"stale\":%ld,\"peak_rss_mb\":%.1f",
            c.received, c.applied, c.dropped, c.duplicated, c.malformed, c.skippedMessages, session.unknownLabels(), session.heldSamples(),
            session.heldPoseFrames(), c.waiting, c.rejected, p50, p99, latencyClock, stopped.c_str(), jsonString(backend->evaluator->description()).c_str(),
            c.stale, toolkit::peakResidentMb());
        if (window)
            std::printf(
                ",\"window_device\":%s,\"window_frames\":%llu,\"window_latency_ms_p50\":%.4f,\"window_latency_ms_p99\":%.4f,\"window_latency_clock\":\"%s\"",
                jsonString(window->deviceName()).c_str(), static_cast<unsigned long long>(windowLatencies.count()), w50, w99, windowClock.c_str());
        if (weightsSender) std::printf(",\"weights_sent\":%ld,\"weights_unsent\":%ld", weightsSent, weightsUnsent);
        std::printf(
            ",\"cleaning\":{\"mode\":\"%s\",\"rejected_samples\":%ld,\"frozen_samples\":%ld,\"swaps\":%ld,\"unresolved_jumps\":%ld,\"max_jitter_mm\":%.4g}",
            cleaningModeName(cleaning.mode), cleaned.rejectedSamples, cleaned.frozenSamples, cleaned.swaps, cleaned.unresolvedJumps, cleaned.maxJitterMm);
        if (out)
            std::printf(",\"recorded_frames\":%d,\"recording_error\":%s", out->flushed(), recordingError.empty() ? "null" : jsonString(recordingError).c_str());
        const auto orNull = [](const std::optional<std::string>& text) { return text ? jsonString(*text) : std::string("null"); };
        std::printf(",\"backend_error\":%s,\"cpu_from_frame\":%s,\"window_error\":%s", orNull(backendError).c_str(),
                    cpuFromFrame ? std::to_string(*cpuFromFrame).c_str() : "null", orNull(windowError).c_str());
        std::printf("}\n");
    } else if (chatty) {
        std::cout << "facedrive live: stopped (" << stopped << "): " << c.received << " datagrams, " << c.applied << " frames applied, " << c.dropped
                  << " dropped late, " << c.stale << " stale (newer ones waited), " << c.duplicated << " duplicated, " << c.malformed << " malformed, "
                  << c.skippedMessages << " messages skipped, " << session.unknownLabels() << " unknown labels, " << c.waiting << " before the neutral frame, "
                  << c.rejected << " rejected\n"
                  << "  latency (arrival to vertices written): p50 " << p50 << " ms, p99 " << p99 << " ms (" << latencyClock << ")\n";
        if (window)
            std::cout << "  window (" << window->deviceName() << "): " << windowLatencies.count() << " frames drawn, arrival to vertices written p50 " << w50
                      << " ms, p99 " << w99 << " ms (" << windowClock << ")\n";
        if (cleaning.mode != CleaningMode::None)
            std::cout << "  cleaning (" << cleaningModeName(cleaning.mode) << "): " << cleaned.rejectedSamples << " samples left out (jumps), "
                      << cleaned.frozenSamples << " frozen, " << cleaned.swaps << " label swaps undone, " << cleaned.unresolvedJumps
                      << " jumps taken as they came, jitter up to " << cleaned.maxJitterMm << " mm\n";
        if (!session.lastRejection().empty()) std::cout << "  last rejection: " << printable(session.lastRejection()) << '\n';
        if (out)
            std::cout << "  wrote " << printable(args.out) << " (PC2, " << out->flushed() << " frames, one sample per applied frame"
                      << (recordingError.empty() ? "" : "; recording stopped early: " + printable(recordingError)) << ")\n";
        if (weightsSender) std::cout << "  sent the weights of " << weightsSent << " frames to " << args.sendWeights << " (" << weightsUnsent << " refused)\n";
    }
    return 0;
}

}  // namespace

Command addLiveCommand(CLI::App& parent) {
    auto a = std::make_shared<LiveArgs>();
    CLI::App* app = parent.add_subcommand("live", "Deform a face from markers arriving over OSC (UDP) as they come");
    addRigInputOptions(app, a->rig, a->mesh);
    app->add_option("--listen", a->listen, "Where to listen for markers: udp://HOST:PORT (port 0: any free one, printed)");
    app->add_option("--video", a->video,
                    "Or a face from a camera (/dev/videoN, V4L2) or a video file (played at its frame rate), tracked and lifted onto a rig made from a "
                    "video (rig --video)");
    app->add_option("--out", a->out, "Record OUT.pc2, one sample per applied frame, in the order applied");
    app->add_option("--send-weights", a->sendWeights,
                    "After each applied frame, send its blendshape weights as OSC to udp://HOST:PORT (/facedrive/frame i, /facedrive/weight sf per shape)");
    app->add_option("--frames", a->frames, "Stop after this many applied frames (0: until stopped)")->check(CLI::NonNegativeNumber);
    app->add_option("--timeout", a->timeout, "Stop after this many seconds without data")->check(CLI::PositiveNumber)->capture_default_str();
    app->add_option("--max-backlog", a->maxBacklog,
                    "Frames waiting at once that are all applied, in order; more waiting means live has fallen behind: the newest alone is applied, the "
                    "rest counted stale")
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    addBackendOption(app, a->backend);
    app->add_option("--threads", a->threads,
                    "CPU threads deforming each frame (default: 1 or the core count, whichever deforms the first frames faster; waking threads for a small "
                    "face can cost more than it saves)")
        ->check(CLI::PositiveNumber);
    app->add_option("--method", a->method,
                    "Deformation: blendshapes (the default on a rig with a basis), blendshapes-only, biharmonic (the default without), hybrid, pbw, rbf, grbf")
        ->check(CLI::IsMember(methodNames()));
    app->add_option("--alpha", a->alpha, "Blend of hybrid: 1 = pure PBW, 0 = pure RBF (default: the rig's, else 0.5)")->check(CLI::Range(0.0, 1.0));
    addDeformationOptions(app, a->deformation);
    app->add_option("--neutral", a->neutral, "A capture holding the neutral face (its --neutral-frame); default: the first complete frame received");
    app->add_option("--label-map", a->labelMap, "JSON object renaming the tracker's labels to rig feature names");
    app->add_option("--one-euro", a->oneEuro,
                    "Jitter filter on the markers (Casiez et al. 2012): MIN_CUTOFF_HZ,BETA[,DERIVATIVE_CUTOFF_HZ], e.g. 1,0.5 (default: off)");
    addVideoOptions(app, a->deformation, false);
    app->add_option("--rate", a->rate,
                    "The tracker's frame rate: the cleaning's thresholds (a face moves further between frames at a lower rate) and --one-euro's time steps "
                    "(default 60; with --video, the video's)")
        ->check(CLI::PositiveNumber);
    app->add_flag("--window", a->window,
                  "Show the face in a window (a Vulkan swapchain; needs a display, e.g. xvfb-run), deformed by the GPU runtime into its vertex buffer");
    app->add_option("--window-size", a->windowSize, "WIDTHxHEIGHT of the window")->capture_default_str();
    app->add_option("--window-capture", a->windowCapture, "At the end, draw the last pose once more and write the swapchain image, read back, as PNG");
    app->add_flag("--strict", a->strict, "A recording that cannot be written (a full disk) stops live; by default recording stops and deforming goes on");
    app->add_flag("--json", a->json, "Print one JSON summary object at the end");
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    return {app, [a] { return runLive(*a); }};
}

}  // namespace fd::cli
