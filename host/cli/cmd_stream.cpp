// `facedrive stream`: replays a capture in real time as facedrive's live protocol (OSC
// over UDP), optionally losing and delaying frames, so that `live` can be tried and
// tested on the loopback.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <queue>
#include <random>
#include <thread>

#include <facedrive/capture/marker_filters.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/live/osc_frames.h>
#include <facedrive/live/udp_socket.h>
#include "commands.h"
#include "stop_signal.h"

namespace fd::cli {
namespace {

struct StreamArgs {
    std::string capture, to, labelMap;
    double rate = 0;  // 0: the capture's
    bool loop = false;
    double drop = 0;
    double jitterMs = 0;
    unsigned seed = 1;
    bool quiet = false;
};

using Clock = std::chrono::steady_clock;

int runStream(const StreamArgs& args) {
    auto capture = readMocap(args.capture);
    if (!capture) return reportError(capture.error());
    if (!args.labelMap.empty()) {
        auto map = readLabelMap(args.labelMap);
        if (!map) return reportError(map.error());
        if (auto renamed = renameMarkers(*capture, *map, args.capture); !renamed) return reportError(renamed.error());
    }
    const double rate = args.rate > 0 ? args.rate : capture->rateHz;
    if (!(rate > 0)) return reportError(makeError(ErrorCode::InvalidInput, args.capture + ": the file gives no frame rate: give --rate"));
    if (capture->frameCount() == 0) return reportError(makeError(ErrorCode::InvalidInput, args.capture + ": no frames"));
    auto address = live::parseUdpUrl(args.to, "--to");
    if (!address) return reportError(address.error());
    auto sender = live::UdpSender::connect(*address);
    if (!sender) return reportError(sender.error());
    watchStopSignals();

    std::mt19937 random(args.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto period = std::chrono::duration<double>(1.0 / rate);
    // Frames in order of their (jittered) send times: a later frame may overtake.
    using Pending = std::pair<Clock::time_point, int>;  // send time, frame number
    std::priority_queue<Pending, std::vector<Pending>, std::greater<>> pending;
    const int frames = capture->frameCount();
    const auto start = Clock::now();
    long sent = 0, dropped = 0, failed = 0;
    int next = 0;  // the next frame number to schedule
    live::LiveFrame frame;
    while (!stopRequested()) {
        const auto now = Clock::now();
        // Schedule every frame whose nominal time has come.
        while ((args.loop || next < frames) && start + std::chrono::duration_cast<Clock::duration>(next * period) <= now) {
            const bool lost = unit(random) < args.drop;
            const double delay = args.jitterMs * unit(random);
            if (lost) ++dropped;
            else pending.push({start + std::chrono::duration_cast<Clock::duration>(next * period + std::chrono::duration<double, std::milli>(delay)), next});
            ++next;
        }
        while (!pending.empty() && pending.top().first <= now) {
            const int number = pending.top().second;
            pending.pop();
            const int k = number % frames;
            frame.number = number;
            frame.markers.clear();
            for (int m = 0; m < capture->markerCount(); ++m) {
                const auto p = capture->positions.block<1, 3>(k, 3 * m);
                frame.markers.push_back({capture->labels[m], static_cast<float>(p(0)), static_cast<float>(p(1)), static_cast<float>(p(2))});
            }
            if (sender->send(live::encodeFrame(frame))) ++sent;
            else ++failed;  // nobody listening yet: UDP goes on
        }
        if (!args.loop && next >= frames && pending.empty()) break;
        Clock::time_point wake = start + std::chrono::duration_cast<Clock::duration>(next * period);
        if (!pending.empty()) wake = std::min(wake, pending.top().first);
        std::this_thread::sleep_until(std::min(wake, Clock::now() + std::chrono::milliseconds(50)));
    }
    if (!args.quiet)
        std::printf("facedrive stream: %ld frames sent to %s at %g Hz, %ld dropped on purpose (--drop), %ld not delivered\n", sent,
                    live::udpUrl(*address).c_str(), rate, dropped, failed);
    return 0;
}

}  // namespace

Command addStreamCommand(CLI::App& parent) {
    auto a = std::make_shared<StreamArgs>();
    CLI::App* app = parent.add_subcommand("stream", "Replay a capture in real time as OSC over UDP (facedrive's live protocol)");
    app->add_option("capture", a->capture, "Marker capture: .c3d, .trc or .csv")->required();
    app->add_option("--to", a->to, "Where to send: udp://HOST:PORT")->required();
    app->add_option("--rate", a->rate, "Frames per second (default: the capture's)")->check(CLI::PositiveNumber);
    app->add_flag("--loop", a->loop, "Start over at the end (frame numbers keep counting) until interrupted");
    app->add_option("--drop", a->drop, "Lose this fraction of the frames at random")->check(CLI::Range(0.0, 1.0));
    app->add_option("--jitter", a->jitterMs, "Delay each frame by up to this many milliseconds at random (frames may arrive out of order)")
        ->check(CLI::NonNegativeNumber);
    app->add_option("--seed", a->seed, "Seed of --drop and --jitter")->capture_default_str();
    app->add_option("--label-map", a->labelMap, "JSON object renaming capture labels before sending");
    app->add_flag("--quiet", a->quiet, "Print nothing but errors");
    return {app, [a] { return runStream(*a); }};
}

}  // namespace fd::cli
