// `facedrive stream` into `facedrive live` on the loopback: real UDP sockets, both real
// processes. The recording equals `animate` of the same capture; lost and late frames are
// reported and the applied ones still equal animate's; garbage does not stop the show.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include <signal.h>
#include <lo/lo.h>

#include <facedrive/capture/mocap_csv.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/io/weight_tracks.h>
#include <facedrive/live/osc_frames.h>
#include <facedrive/live/udp_socket.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>
#include "cli/cli_runner.h"
#include "cli/png_file.h"
#include "live/osc_arguments.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;
constexpr int kFrames = 40;
// The demo's performance squeezed into 40 frames blinks in about two: the whole-take
// cleaner takes each blink's peak for a spike, and live, which cannot look ahead, does not.
// These tests compare the streaming path itself, so both run uncleaned (the live cleaner
// against the whole-take one: tests/engine/capture/marker_cleaning_test.cpp).
const std::string kUncleaned = " --clean none";

/// The environment that puts the test layer (tests/support/lose_device_layer.cpp) in the
/// loader's chain of the command it prefixes, losing the device after `submits` submits.
std::string losingTheDeviceAfter(int submits) {
    return std::string("VK_LAYER_PATH=") + FACEDRIVE_LAYER_DIR +
           ":/usr/share/vulkan/explicit_layer.d VK_INSTANCE_LAYERS=VK_LAYER_FACEDRIVE_lose_device FACEDRIVE_LOSE_DEVICE_AFTER_SUBMITS=" +
           std::to_string(submits) + " ";
}

/// Skips a test that needs a screen when xvfb-run is missing; on CI that is a failure.
#define FD_REQUIRE_XVFB()                                                                            \
    do {                                                                                             \
        if (runCommand("command -v xvfb-run").exitCode != 0) {                                       \
            const char* ci = std::getenv("CI");                                                      \
            if (ci && std::string(ci) == "true") FAIL() << "xvfb-run is missing (apt package xvfb)"; \
            GTEST_SKIP() << "xvfb-run is not installed (apt package xvfb)";                          \
        }                                                                                            \
    } while (false)

/// A free loopback port: bound by the system, then released for `live`.
uint16_t freePort() {
    auto probe = live::UdpReceiver::bind({"127.0.0.1", 0});
    return probe.ok() ? probe->boundAddress().port : 0;
}

/// Whether a UDP socket is bound to `port` (the kernel's table, /proc/net/udp: probing by
/// binding the port could take it from the `live` about to bind it).
bool boundNow(uint16_t port) {
    std::ifstream table("/proc/net/udp");
    std::string line;
    std::getline(table, line);  // the header
    char wanted[8];
    std::snprintf(wanted, sizeof wanted, ":%04X", port);
    while (std::getline(table, line)) {
        std::istringstream fields(line);
        std::string slot, local;
        fields >> slot >> local;
        if (local.size() > 5 && local.compare(local.size() - 5, 5, wanted) == 0) return true;
    }
    return false;
}

/// Waits until something listens on `port`, up to 30 s.
bool waitUntilBound(uint16_t port) {
    for (int i = 0; i < 3000; ++i) {
        if (boundNow(port)) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

class CliLive : public ::testing::Test {
protected:
    void SetUp() override {
        dir = makeTempDir(std::string("live_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        ASSERT_EQ(runFacedrive("demo --quiet --frames " + std::to_string(kFrames) + " --out " + dir).exitCode, 0);
        const auto animate =
            runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/capture.csv --out " + dir + "/animate.pc2 --quiet" + kUncleaned);
        ASSERT_EQ(animate.exitCode, 0) << animate.output;
        auto cache = readPointCache(dir + "/animate.pc2");
        ASSERT_TRUE(cache.ok());
        reference = *cache;
        auto mesh = readObj(dir + "/face.obj");
        ASSERT_TRUE(mesh.ok());
        tolerance = 1e-5 * boundingBoxDiagonal(mesh->mesh.vertices);
        port = freePort();
        ASSERT_NE(port, 0);
        url = "udp://127.0.0.1:" + std::to_string(port);
    }
    void TearDown() override { fs::remove_all(dir); }

    /// Runs `live` with `options` in the background, then `during` once it listens.
    CliRun runLive(const std::string& options, const std::function<void()>& during) {
        CliRun run;
        std::thread live(
            [&] { run = runFacedrive("live --rig " + dir + "/rig.json --listen " + url + " --out " + dir + "/live.pc2 --json " + options + kUncleaned); });
        EXPECT_TRUE(waitUntilBound(port)) << "live never listened on " << url;
        during();
        live.join();
        return run;
    }
    nlohmann::json summary(const CliRun& run) {
        const size_t at = run.output.rfind("{\"received\"");
        EXPECT_NE(at, std::string::npos) << run.output;
        return at == std::string::npos ? nlohmann::json::object() : nlohmann::json::parse(run.output.substr(at));
    }
    /// The worst difference between a recorded sample and animate's frame `k`.
    double difference(const std::vector<float>& sample, int k) const {
        double worst = 0;
        for (size_t i = 0; i < sample.size(); ++i) worst = std::max(worst, double(std::abs(sample[i] - reference.samples[k][i])));
        return worst;
    }
    std::string dir, url;
    uint16_t port = 0;
    PointCache reference;
    double tolerance = 0;
};

TEST_F(CliLive, StreamedWithoutLossTheRecordingEqualsAnimate) {
    CliRun stream;
    const CliRun live = runLive("--frames " + std::to_string(kFrames) + " --timeout 30",
                                [&] { stream = runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 120"); });
    ASSERT_EQ(live.exitCode, 0) << live.output;
    ASSERT_EQ(stream.exitCode, 0) << stream.output;
    const auto s = summary(live);
    EXPECT_EQ(s["received"], kFrames);
    EXPECT_EQ(s["applied"], kFrames);
    EXPECT_EQ(s["dropped"], 0);
    EXPECT_EQ(s["malformed"], 0);
    EXPECT_EQ(s["stopped"], "frames");
    EXPECT_GT(s["latency_ms_p99"].get<double>(), 0.0);
    auto recorded = readPointCache(dir + "/live.pc2");
    ASSERT_TRUE(recorded.ok()) << recorded.error().message;
    ASSERT_EQ(recorded->samples.size(), static_cast<size_t>(kFrames));
    for (int k = 0; k < kFrames; ++k) ASSERT_LE(difference(recorded->samples[k], k), tolerance) << "frame " << k;
}

// A clean, fast take (facecap_dev's: noiseless skin at 30 Hz, a jaw that opens 24 mm in a
// frame, skin that keeps exactly still while its neighbours move): live with its default
// cleaning finds nothing and records what animate with its default cleaning writes. (Both
// unstabilised: animate sees that this head does not move, live cannot know it will not.)
TEST(CliLiveCleaning, ACleanFastTakeRecordsWhatAnimateWrites) {
    const std::string data = std::string(FACEDRIVE_SHARED_DATA) + "/facecap_dev";
    if (!fs::exists(data + "/markers.csv")) GTEST_SKIP() << "no shared data";
    const std::string dir = makeTempDir("live_clean_fast_take");
    const std::string rig = " --rig " + data + "/rig.json", take = data + "/markers.csv";
    const auto animate = runFacedrive("animate" + rig + " --mocap " + take + " --out " + dir + "/animate.pc2 --quiet --stabilize none");
    ASSERT_EQ(animate.exitCode, 0) << animate.output;
    const uint16_t port = freePort();
    ASSERT_NE(port, 0);
    const std::string url = "udp://127.0.0.1:" + std::to_string(port);
    CliRun live, stream;
    std::thread listening([&] {
        live = runFacedrive("live" + rig + " --listen " + url + " --out " + dir + "/live.pc2 --json --frames 335 --timeout 60 --rate 30 --stabilize none");
    });
    EXPECT_TRUE(waitUntilBound(port)) << "live never listened on " << url;
    stream = runFacedrive("stream " + take + " --to " + url + " --rate 300");
    listening.join();
    ASSERT_EQ(live.exitCode, 0) << live.output;
    ASSERT_EQ(stream.exitCode, 0) << stream.output;
    const size_t at = live.output.rfind("{\"received\"");
    ASSERT_NE(at, std::string::npos) << live.output;
    const auto s = nlohmann::json::parse(live.output.substr(at));
    EXPECT_EQ(s["applied"], 335);
    for (const char* count : {"rejected_samples", "frozen_samples", "swaps", "unresolved_jumps"}) EXPECT_EQ(s["cleaning"][count], 0) << count;
    auto offline = readPointCache(dir + "/animate.pc2"), recorded = readPointCache(dir + "/live.pc2");
    auto mesh = readObj(data + "/face.obj");
    ASSERT_TRUE(offline.ok() && recorded.ok() && mesh.ok());
    ASSERT_EQ(recorded->samples.size(), offline->samples.size());
    const double tolerance = 1e-5 * boundingBoxDiagonal(mesh->mesh.vertices);
    for (size_t k = 0; k < offline->samples.size(); ++k)
        for (size_t i = 0; i < offline->samples[k].size(); ++i)
            ASSERT_LE(std::abs(recorded->samples[k][i] - offline->samples[k][i]), tolerance) << "frame " << k;
    fs::remove_all(dir);
}

// The same on the Vulkan evaluator, against animate on it.
TEST_F(CliLive, OnVulkanTheRecordingEqualsAnimateOnVulkan) {
    const auto devices = runFacedrive("info --vulkan");
    const char* ci = std::getenv("CI");
    if ((devices.exitCode != 0 || devices.output.find("no Vulkan devices") != std::string::npos) && !(ci && std::string(ci) == "true"))
        GTEST_SKIP() << "no Vulkan device: " << devices.output;
    const auto animate = runFacedrive("animate --rig " + dir + "/rig.json --mocap " + dir + "/capture.csv --out " + dir +
                                      "/animate_vk.pc2 --quiet --backend vulkan" + kUncleaned);
    ASSERT_EQ(animate.exitCode, 0) << animate.output;
    auto onDevice = readPointCache(dir + "/animate_vk.pc2");
    ASSERT_TRUE(onDevice.ok());
    reference = *onDevice;
    CliRun stream;
    const CliRun live = runLive("--frames " + std::to_string(kFrames) + " --timeout 30 --backend vulkan",
                                [&] { stream = runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 120"); });
    ASSERT_EQ(live.exitCode, 0) << live.output;
    const auto s = summary(live);
    EXPECT_NE(s["backend"].get<std::string>().find("vulkan"), std::string::npos);
    EXPECT_TRUE(s["latency_clock"] == "calibrated device timestamps" || s["latency_clock"] == "host") << s["latency_clock"];
    EXPECT_GT(s["latency_ms_p50"].get<double>(), 0.0);
    auto recorded = readPointCache(dir + "/live.pc2");
    ASSERT_TRUE(recorded.ok());
    ASSERT_EQ(recorded->samples.size(), static_cast<size_t>(kFrames));
    for (int k = 0; k < kFrames; ++k) ASSERT_LE(difference(recorded->samples[k], k), tolerance) << "frame " << k;
}

// Lost and delayed frames: the late ones are dropped, and each applied frame is animate's
// frame of the same number (the neutral is the capture's frame 0, as for animate, even if
// frame 0 was lost). Frames are identified by matching: applied in increasing order.
TEST_F(CliLive, LossAndJitterAreReportedAndTheAppliedFramesEqualAnimates) {
    CliRun stream;
    const CliRun live = runLive("--timeout 4 --neutral " + dir + "/capture.csv",
                                [&] { stream = runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 120 --drop 0.2 --jitter 20 --seed 5"); });
    ASSERT_EQ(live.exitCode, 0) << live.output;
    ASSERT_EQ(stream.exitCode, 0) << stream.output;
    const auto s = summary(live);
    const size_t at = stream.output.find(" dropped on purpose");
    ASSERT_NE(at, std::string::npos) << stream.output;
    const int lost = std::stoi(stream.output.substr(stream.output.rfind(", ", at) + 2));
    EXPECT_GT(lost, 0);
    EXPECT_EQ(s["received"], kFrames - lost);
    EXPECT_EQ(s["applied"].get<int>() + s["dropped"].get<int>() + s["duplicated"].get<int>() + s["stale"].get<int>(), kFrames - lost);
    EXPECT_GT(s["dropped"].get<int>(), 0) << "20 ms of jitter at 120 Hz reorders some frames\n" << stream.output << live.output;
    EXPECT_EQ(s["stopped"], "timeout");
    auto recorded = readPointCache(dir + "/live.pc2");
    ASSERT_TRUE(recorded.ok());
    ASSERT_EQ(recorded->samples.size(), s["applied"].get<size_t>());
    int previous = -1;  // the animate frame the last sample was
    for (size_t j = 0; j < recorded->samples.size(); ++j) {
        int k = previous + 1;
        while (k < kFrames && difference(recorded->samples[j], k) > tolerance) ++k;
        ASSERT_LT(k, kFrames) << "applied frame " << j << " is none of animate's frames after " << previous;
        previous = k;
    }
}

// A device lost mid-take (a layer in the loader's chain that returns VK_ERROR_DEVICE_LOST
// once 15 queue submits are done, as a hung GPU's driver would): live says so once,
// deforms on the CPU from that frame on, and the recording holds every frame of the take,
// before and after the switch, as animate makes them.
TEST_F(CliLive, ALostDeviceGoesOnOnTheCpuWithoutLosingAFrame) {
    const std::string layer = losingTheDeviceAfter(15);
    CliRun live;
    std::thread background([&] {
        live = runCommand(layer + FACEDRIVE_CLI_PATH + " live --rig " + dir + "/rig.json --listen " + url + " --out " + dir + "/lost.pc2 --json --frames " +
                          std::to_string(kFrames) + " --timeout 30 --backend vulkan --max-backlog 64" + kUncleaned + " 2>&1");
    });
    ASSERT_TRUE(waitUntilBound(port));
    const CliRun stream = runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 120");
    background.join();
    ASSERT_EQ(live.exitCode, 0) << live.output;
    const auto s = summary(live);
    EXPECT_EQ(s["applied"], kFrames);
    ASSERT_TRUE(s["backend_error"].is_string()) << live.output;
    EXPECT_NE(s["backend_error"].get<std::string>().find("VK_ERROR_DEVICE_LOST"), std::string::npos) << live.output;
    const int switched = s["cpu_from_frame"];
    EXPECT_GT(switched, 0);
    EXPECT_LT(switched, kFrames - 1);
    const size_t warned = live.output.find("deforming on the CPU from this frame on");
    EXPECT_NE(warned, std::string::npos) << live.output;
    EXPECT_EQ(live.output.find("deforming on the CPU", warned + 1), std::string::npos) << "said once\n" << live.output;
    auto recorded = readPointCache(dir + "/lost.pc2");
    ASSERT_TRUE(recorded.ok()) << recorded.error().message;
    ASSERT_EQ(recorded->samples.size(), static_cast<size_t>(kFrames));
    for (int k = 0; k < kFrames; ++k) EXPECT_LE(difference(recorded->samples[k], k), tolerance) << "frame " << k << " (the CPU from " << switched << ")";
}

// Live cleans by default: a swap undone (and its swap back), a spike left out, both in
// the summary.
TEST_F(CliLive, ASwapAndASpikeAreCleanedAsTheyArrive) {
    auto read = readMocap(dir + "/capture.csv");
    ASSERT_TRUE(read.ok());
    MarkerSet faulty = *read;
    const int a = faulty.markerIndex("Cheek_L"), b = faulty.markerIndex("CheekLow_L"), spiked = faulty.markerIndex("NoseTip");
    for (int k = 10; k < 20; ++k)
        for (int c = 0; c < 3; ++c) std::swap(faulty.positions(k, 3 * a + c), faulty.positions(k, 3 * b + c));
    faulty.positions(25, 3 * spiked + 2) += 3.0;  // 3 cm for one frame
    writeText(dir + "/faulty.csv", formatMocapCsv(faulty));
    CliRun live, stream;
    std::thread background(
        [&] { live = runFacedrive("live --rig " + dir + "/rig.json --listen " + url + " --json --frames " + std::to_string(kFrames) + " --timeout 30"); });
    ASSERT_TRUE(waitUntilBound(port));
    stream = runFacedrive("stream " + dir + "/faulty.csv --to " + url + " --rate 120");
    background.join();
    ASSERT_EQ(live.exitCode, 0) << live.output;
    const auto s = summary(live)["cleaning"];
    EXPECT_EQ(s["mode"], "repair") << live.output;
    EXPECT_EQ(s["swaps"], 2) << live.output;
    // The spike, and the upper lids, which squeezed into 40 frames close faster than any
    // lid can: left out until they have stayed consistent for three frames.
    EXPECT_GE(s["rejected_samples"].get<int>(), 1) << live.output;
}

// Overload and hostile senders on the loopback: bursts of hundreds of frames, a second
// sender interleaving older frame numbers, random bytes and datagrams at UDP's size
// limit. live applies the newest frame of each burst (the rest counted stale or late),
// accounts for every datagram it read, records exactly what it applied, never stops
// before its timeout, and its memory does not grow with the flood.
TEST_F(CliLive, AFloodOfHostileSendersIsCountedAndNeverGrowsIt) {
    auto read = readMocap(dir + "/capture.csv");
    ASSERT_TRUE(read.ok());
    const MarkerSet capture = *read;
    const auto frame = [&](int32_t number) {
        live::LiveFrame f;
        f.number = number;
        const int k = ((number % kFrames) + kFrames) % kFrames;
        for (int m = 0; m < capture.markerCount(); ++m)
            f.markers.push_back(
                {capture.labels[m], float(capture.positions(k, 3 * m)), float(capture.positions(k, 3 * m + 1)), float(capture.positions(k, 3 * m + 2))});
        return live::encodeFrame(f);
    };
    const auto runWith = [&](const std::string& out, const std::function<void()>& send) {
        CliRun live;
        std::thread background([&] { live = runFacedrive("live --rig " + dir + "/rig.json --listen " + url + " --json --timeout 1.5 --out " + out); });
        EXPECT_TRUE(waitUntilBound(port));
        send();
        background.join();
        EXPECT_EQ(live.exitCode, 0) << live.output;
        return summary(live);
    };
    // The same face at the capture's own pace, for its memory.
    const auto calm = runWith(dir + "/calm.pc2", [&] { runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 120"); });
    long sent = 0;
    const auto flood = runWith(dir + "/flood.pc2", [&] {
        auto first = live::UdpSender::connect({"127.0.0.1", port}), second = live::UdpSender::connect({"127.0.0.1", port});
        ASSERT_TRUE(first.ok() && second.ok());
        std::mt19937 random(4);
        int32_t number = 0;
        for (int burst = 0; burst < 10; ++burst) {
            for (int i = 0; i < 300; ++i) {
                sent += first->send(frame(number++)).ok();
                if (i % 10 == 0) sent += second->send(frame(number - 200)).ok();  // older numbers, interleaved
            }
            for (int i = 0; i < 20; ++i) {
                std::vector<uint8_t> bytes(i < 2 ? 65507 : 1 + random() % 2000);  // two at UDP's limit
                for (auto& b : bytes) b = static_cast<uint8_t>(random());
                sent += first->send(bytes).ok();
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(30));
        }
    });
    std::printf("  sent %ld datagrams; live: %s\n", sent, flood.dump().c_str());
    EXPECT_EQ(flood["stopped"], "timeout");
    const long received = flood["received"], applied = flood["applied"];
    EXPECT_LE(received, sent);  // the kernel drops what overflows its buffer
    EXPECT_GE(applied, 10);     // at least the newest of each burst
    EXPECT_GT(flood["stale"].get<long>(), 0) << flood.dump();
    EXPECT_GT(flood["malformed"].get<long>(), 0) << flood.dump();
    // Every datagram read is accounted for.
    EXPECT_EQ(received, applied + flood["stale"].get<long>() + flood["dropped"].get<long>() + flood["duplicated"].get<long>() + flood["malformed"].get<long>() +
                            flood["waiting_for_neutral"].get<long>() + flood["rejected"].get<long>())
        << flood.dump();
    auto recorded = readPointCache(dir + "/flood.pc2");
    ASSERT_TRUE(recorded.ok()) << recorded.error().message;
    EXPECT_EQ(static_cast<long>(recorded->samples.size()), applied);
    EXPECT_LT(flood["peak_rss_mb"].get<double>(), calm["peak_rss_mb"].get<double>() + 20.0) << calm.dump() << "\n" << flood.dump();
}

// Garbage between good frames: every kind is counted, none stops live or changes a frame.
TEST_F(CliLive, MalformedDatagramsAreCountedAndTheShowGoesOn) {
    CliRun stream;
    const CliRun live = runLive("--frames " + std::to_string(kFrames) + " --timeout 30", [&] {
        auto sender = live::UdpSender::connect({"127.0.0.1", port});
        ASSERT_TRUE(sender.ok());
        std::mt19937 random(9);
        std::vector<std::vector<uint8_t>> garbage;
        for (int i = 0; i < 20; ++i) {
            std::vector<uint8_t> bytes(1 + random() % 600);
            for (auto& b : bytes) b = static_cast<uint8_t>(random());
            garbage.push_back(bytes);
        }
        const std::vector<uint8_t> good = live::encodeFrame({0, {{"ForeHead_M", 1, 2, 3}}, 0});
        garbage.emplace_back(good.begin(), good.begin() + good.size() / 2);  // truncated
        std::vector<uint8_t> lying = good;
        lying[16] = 0x40;  // an element size that lies
        garbage.push_back(lying);
        garbage.push_back(std::vector<uint8_t>(60000, 0x23));                    // huge, starts with '#'
        live::LiveFrame longLabel{-5, {{std::string(10000, 'L'), 1, 2, 3}}, 0};  // an old frame with an over-long label
        garbage.push_back(live::encodeFrame(longLabel));
        for (const auto& g : garbage) EXPECT_TRUE(sender->send(g).ok());
        stream = runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 120");
    });
    ASSERT_EQ(live.exitCode, 0) << live.output;
    ASSERT_EQ(stream.exitCode, 0) << stream.output;
    const auto s = summary(live);
    EXPECT_EQ(s["applied"], kFrames);
    EXPECT_GE(s["malformed"].get<int>(), 23);                                              // the random ones (all but a lucky few), truncated, lying, huge
    EXPECT_GE(s["skipped_messages"].get<int>() + s["waiting_for_neutral"].get<int>(), 1);  // the long label
    auto recorded = readPointCache(dir + "/live.pc2");
    ASSERT_TRUE(recorded.ok());
    ASSERT_EQ(recorded->samples.size(), static_cast<size_t>(kFrames));
    for (int k = 0; k < kFrames; ++k) ASSERT_LE(difference(recorded->samples[k], k), tolerance) << "frame " << k;
}

// The jitter filter is on only when asked for, and then it smooths: frames lag behind
// animate's, by less than the motion itself.
TEST_F(CliLive, TheOneEuroFilterSmoothsWhenAskedFor) {
    CliRun stream;
    const CliRun live = runLive("--frames " + std::to_string(kFrames) + " --timeout 30 --one-euro 1,0 --rate 120",
                                [&] { stream = runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 120"); });
    ASSERT_EQ(live.exitCode, 0) << live.output;
    auto recorded = readPointCache(dir + "/live.pc2");
    ASSERT_TRUE(recorded.ok());
    ASSERT_EQ(recorded->samples.size(), static_cast<size_t>(kFrames));
    double worst = 0, motion = 0;
    for (int k = 0; k < kFrames; ++k) {
        worst = std::max(worst, difference(recorded->samples[k], k));
        for (size_t i = 0; i < reference.samples[k].size(); ++i) motion = std::max(motion, double(std::abs(reference.samples[k][i] - reference.samples[0][i])));
    }
    EXPECT_GT(worst, 100 * tolerance) << "the filter changed nothing";
    EXPECT_LT(worst, motion) << "the filter lags by more than the whole motion";
    EXPECT_LE(difference(recorded->samples[0], 0), tolerance) << "the first frame passes as it is";
}

// A tracker with its own label: `stream --label-map` renames it on the way out, `live
// --label-map` back; without live's map the feature is unknown and no frame is complete.
TEST_F(CliLive, ALabelMapRenamesWhatTheTrackerSends) {
    const std::string feature = "NoseTip";  // a feature of the demo's rig
    ASSERT_NE(readText(dir + "/rig.json").find("\"" + feature + "\""), std::string::npos);
    writeText(dir + "/out.json", "{\"" + feature + "\": \"Tracker_1\"}");
    writeText(dir + "/in.json", "{\"Tracker_1\": \"" + feature + "\"}");
    const std::string send = "stream " + dir + "/capture.csv --to " + url + " --rate 120 --label-map " + dir + "/out.json";
    CliRun stream;
    CliRun live = runLive("--frames " + std::to_string(kFrames) + " --timeout 30 --label-map " + dir + "/in.json", [&] { stream = runFacedrive(send); });
    ASSERT_EQ(live.exitCode, 0) << live.output;
    auto recorded = readPointCache(dir + "/live.pc2");
    ASSERT_TRUE(recorded.ok());
    ASSERT_EQ(recorded->samples.size(), static_cast<size_t>(kFrames));
    for (int k = 0; k < kFrames; ++k) ASSERT_LE(difference(recorded->samples[k], k), tolerance) << "frame " << k;
    live = runLive("--timeout 2", [&] { stream = runFacedrive(send); });
    ASSERT_EQ(live.exitCode, 0) << live.output;
    const auto s = summary(live);
    EXPECT_EQ(s["applied"], 0);
    EXPECT_EQ(s["waiting_for_neutral"], kFrames);
    EXPECT_EQ(s["unknown_labels"], kFrames);
}

int collectWeights(const char*, const char*, lo_arg** argv, int, lo_message, void* user) {
    static_cast<std::vector<std::vector<float>>*>(user)->back().push_back(oscValue<float>(argv[1]));
    return 0;
}
int collectFrame(const char*, const char*, lo_arg** argv, int, lo_message, void* user) {
    auto* frames = static_cast<std::vector<std::vector<float>>*>(user);
    frames->emplace_back(1, static_cast<float>(oscValue<int32_t>(argv[0])));  // the frame number first, then its weights
    return 0;
}

// A rig with blendshapes (four poses of animate's own output, as an OBJ folder): live
// defaults to the blendshapes method, sends every applied frame's weights over OSC, and
// they, like the recording, equal animate's at the same strength and regularisers (live
// has no take to choose them by). The markers cross the
// wire as float32, and four poses of one performance are nearly collinear: the weights
// move by up to 7e-5 for that (measured), the vertices by less than 1e-5 of the size.
TEST_F(CliLive, TheWeightsOfEveryFrameAreSentAndEqualAnimates) {
    ASSERT_EQ(makePoseBasis(dir), "");
    nlohmann::json rig = nlohmann::json::parse(readText(dir + "/rig.json"));
    rig["blendshapes"] = "shapes";
    writeText(dir + "/rig_shapes.json", rig.dump());
    const std::string rigShapes = " --rig " + dir + "/rig_shapes.json";
    const auto animate = runFacedrive("animate" + rigShapes + " --mocap " + dir + "/capture.csv --blendshape-strength 1 --blendshape-l2 0.01 --out " + dir +
                                      "/shapes.pc2 --weights-out " + dir + "/weights.csv --json --quiet" + kUncleaned);
    ASSERT_EQ(animate.exitCode, 0) << animate.output;
    EXPECT_NE(animate.output.find("\"method\":\"blendshapes\""), std::string::npos) << animate.output;  // the default with a basis
    auto expected = readWeightTrack(dir + "/weights.csv");
    ASSERT_TRUE(expected.ok()) << expected.error().message;
    auto animated = readPointCache(dir + "/shapes.pc2");
    ASSERT_TRUE(animated.ok());

    lo_server receiver = lo_server_new_with_proto(nullptr, LO_UDP, nullptr);
    ASSERT_NE(receiver, nullptr);
    std::vector<std::vector<float>> received;
    lo_server_add_method(receiver, "/facedrive/frame", "i", collectFrame, &received);
    lo_server_add_method(receiver, "/facedrive/weight", "sf", collectWeights, &received);
    CliRun live, stream;
    std::thread background([&] {
        live = runFacedrive("live" + rigShapes + " --listen " + url + " --out " + dir + "/live.pc2 --json --frames " + std::to_string(kFrames) +
                            " --timeout 30 --send-weights udp://127.0.0.1:" + std::to_string(lo_server_get_port(receiver)) + kUncleaned);
    });
    ASSERT_TRUE(waitUntilBound(port));
    stream = runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 120");
    background.join();
    while (lo_server_recv_noblock(receiver, 200) > 0) {}
    lo_server_free(receiver);
    ASSERT_EQ(live.exitCode, 0) << live.output;
    ASSERT_EQ(stream.exitCode, 0) << stream.output;
    EXPECT_EQ(summary(live)["weights_sent"], kFrames);
    ASSERT_EQ(received.size(), static_cast<size_t>(kFrames));
    for (int k = 0; k < kFrames; ++k) {
        ASSERT_EQ(received[k].size(), 5u) << "frame " << k;
        EXPECT_EQ(received[k][0], static_cast<float>(k));
        for (int s = 0; s < 4; ++s) EXPECT_NEAR(received[k][1 + s], expected->weights(k, s), 2e-4) << "frame " << k << ", shape " << s;
    }
    auto recorded = readPointCache(dir + "/live.pc2");
    ASSERT_TRUE(recorded.ok()) << recorded.error().message;
    ASSERT_EQ(recorded->samples.size(), static_cast<size_t>(kFrames));
    for (int k = 0; k < kFrames; ++k)
        for (size_t i = 0; i < recorded->samples[k].size(); ++i) ASSERT_NEAR(recorded->samples[k][i], animated->samples[k][i], tolerance) << "frame " << k;
}

// SIGKILL (a crash, the OOM killer, a power cut) at three seeded moments of a take
// streamed at 20 Hz: each time the recording is a valid PC2 whose frames are the first
// frames of the take as animate makes them, missing at most the last second, and `info`
// calls it an interrupted recording.
TEST_F(CliLive, AKilledRecordingKeepsEveryFrameButTheLastSecond) {
    std::mt19937 random(2026);
    std::uniform_int_distribution<int> moment(600, 1800);  // ms into the 2 s take
    for (int attempt = 0; attempt < 3; ++attempt) {
        const std::string pidFile = dir + "/live.pid", take = dir + "/killed.pc2";
        CliRun live;
        std::thread background([&] {
            live = runCommand(std::string(FACEDRIVE_CLI_PATH) + " live --rig " + dir + "/rig.json --listen " + url + " --out " + take +
                              " --quiet --timeout 60" + kUncleaned + " & echo $! > " + pidFile + "; wait $!");
        });
        ASSERT_TRUE(waitUntilBound(port));
        CliRun stream;
        const auto start = std::chrono::steady_clock::now();
        std::thread streaming([&] { stream = runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 20"); });
        const int killAt = moment(random);
        std::this_thread::sleep_until(start + std::chrono::milliseconds(killAt));
        ASSERT_EQ(::kill(std::stoi(readText(pidFile)), SIGKILL), 0);
        background.join();
        streaming.join();
        EXPECT_NE(live.exitCode, 0);  // killed
        auto recorded = readPointCache(take);
        ASSERT_TRUE(recorded.ok()) << "killed at " << killAt << " ms: " << recorded.error().message;
        const int sent = killAt * 20 / 1000, kept = static_cast<int>(recorded->samples.size());
        EXPECT_GE(kept, sent - 20 - 2) << "killed at " << killAt << " ms";  // the last second at most (and the stream's start)
        ASSERT_LE(kept, kFrames);
        for (int k = 0; k < kept; ++k) ASSERT_LE(difference(recorded->samples[k], k), tolerance) << "frame " << k << ", killed at " << killAt << " ms";
        const auto info = runFacedrive("info " + take);
        EXPECT_NE(info.output.find("an interrupted live recording"), std::string::npos) << info.output;
        fs::remove(take), fs::remove(take + ".recording");
        port = freePort(), url = "udp://127.0.0.1:" + std::to_string(port);  // a fresh port: the killed socket may linger
    }
}

// Ctrl-C (SIGINT) stops live cleanly: exit 0, the summary printed, the recording complete.
TEST_F(CliLive, ASignalStopsItWithTheRecordingComplete) {
    const std::string pidFile = dir + "/live.pid";
    CliRun live;
    std::thread background([&] {
        live = runCommand(std::string(FACEDRIVE_CLI_PATH) + " live --rig " + dir + "/rig.json --listen " + url + " --out " + dir +
                          "/live.pc2 --json --timeout 60 & echo $! > " + pidFile + "; wait $!");
    });
    ASSERT_TRUE(waitUntilBound(port));
    const CliRun stream = runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 120");
    ASSERT_EQ(stream.exitCode, 0) << stream.output;
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // most datagrams applied (a loaded machine may lag)
    const int pid = std::stoi(readText(pidFile));
    ASSERT_EQ(::kill(pid, SIGINT), 0);
    background.join();
    ASSERT_EQ(live.exitCode, 0) << live.output;
    const auto s = summary(live);
    EXPECT_EQ(s["stopped"], "signal");
    EXPECT_GT(s["applied"].get<int>(), 0);
    auto recorded = readPointCache(dir + "/live.pc2");
    ASSERT_TRUE(recorded.ok()) << recorded.error().message;
    EXPECT_EQ(recorded->samples.size(), s["applied"].get<size_t>());  // every applied frame, and the header says so
    EXPECT_EQ(s["recorded_frames"], s["applied"]);
    EXPECT_FALSE(fs::exists(dir + "/live.pc2.recording"));
    EXPECT_NE(runFacedrive("info " + dir + "/live.pc2").output.find("state:            complete"), std::string::npos);
}

/// Pixels of a picture that are not the previews' background.
std::vector<bool> silhouette(const Png& image, int top) {
    std::vector<bool> mask;
    for (int y = top; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const uint8_t* p = image.at(x, y);
            mask.push_back(std::abs(p[0] - 41) + std::abs(p[1] - 43) + std::abs(p[2] - 48) > 6);  // kPreviewBackground
        }
    return mask;
}

double intersectionOverUnion(const std::vector<bool>& a, const std::vector<bool>& b) {
    size_t both = 0, either = 0;
    for (size_t i = 0; i < a.size(); ++i) both += a[i] && b[i], either += a[i] || b[i];
    return either ? double(both) / double(either) : 0.0;
}

// The window's device lost mid-take (the test layer, counting the window's submits alone:
// the frames are deformed on the CPU): the window closes with a warning, and live goes on
// deforming and recording every frame.
TEST_F(CliLive, AWindowWhoseDeviceIsLostClosesAndLiveGoesOn) {
    FD_REQUIRE_XVFB();
    const std::string layer = losingTheDeviceAfter(10);
    CliRun live;
    std::thread background([&] {
        live = runCommand(layer + "xvfb-run -a -n 172 -s '-screen 0 1024x768x24' " + std::string(FACEDRIVE_CLI_PATH) + " live --rig " + dir +
                          "/rig.json --listen " + url + " --out " + dir + "/live.pc2 --json --timeout 30 --frames " + std::to_string(kFrames) +
                          " --window --window-size 240x240 --max-backlog 64" + kUncleaned + " 2>&1");
    });
    EXPECT_TRUE(waitUntilBound(port)) << "live never listened on " << url;
    const CliRun stream = runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 60");
    background.join();
    ASSERT_EQ(live.exitCode, 0) << live.output;
    const auto s = summary(live);
    EXPECT_EQ(s["applied"], kFrames);
    ASSERT_TRUE(s["window_error"].is_string()) << live.output;
    EXPECT_NE(s["window_error"].get<std::string>().find("VK_ERROR_DEVICE_LOST"), std::string::npos) << live.output;
    EXPECT_TRUE(s["backend_error"].is_null()) << live.output;
    EXPECT_NE(live.output.find("closed; live goes on"), std::string::npos) << live.output;
    auto recorded = readPointCache(dir + "/live.pc2");
    ASSERT_TRUE(recorded.ok()) << recorded.error().message;
    ASSERT_EQ(recorded->samples.size(), static_cast<size_t>(kFrames));
    for (int k = 0; k < kFrames; ++k) EXPECT_LE(difference(recorded->samples[k], k), tolerance) << "frame " << k;
}

// --window under Xvfb: the swapchain image read back shows the face, its silhouette that
// of `render`'s picture of the same pose (frame 10, the mouth wide open), not the rest pose's.
TEST_F(CliLive, AWindowShowsTheFaceAsTheOfflineRendererDrawsIt) {
    FD_REQUIRE_XVFB();
    const int frames = 11;
    CliRun live, stream;
    std::thread background([&] {
        live = runCommand("xvfb-run -a -n 171 -s '-screen 0 1024x768x24' " + std::string(FACEDRIVE_CLI_PATH) + " live --rig " + dir + "/rig.json --listen " +
                          url + " --out " + dir + "/live.pc2 --json --timeout 30 --frames " + std::to_string(frames) +
                          " --window --window-size 480x480 --window-capture " + dir +
                          "/shown.png --max-backlog 64");  // the take arrives while the window opens: every frame of it
    });
    EXPECT_TRUE(waitUntilBound(port)) << "live never listened on " << url;
    stream = runFacedrive("stream " + dir + "/capture.csv --to " + url + " --rate 60");
    background.join();
    ASSERT_EQ(live.exitCode, 0) << live.output;
    ASSERT_EQ(stream.exitCode, 0) << stream.output;
    const auto s = summary(live);
    EXPECT_EQ(s["applied"], frames);
    EXPECT_EQ(s["window_frames"], frames + 1);  // and the capture's redraw
    EXPECT_GT(s["window_latency_ms_p50"].get<double>(), 0.0);
    const Png shown = readPng(dir + "/shown.png");
    ASSERT_EQ(shown.width, 480);
    ASSERT_EQ(shown.height, 480);
    for (const auto& [frame, pose] : {std::pair{frames - 1, "posed"}, std::pair{0, "rest"}}) {
        const auto render = runFacedrive("render --rig " + dir + "/rig.json --anim " + dir + "/live.pc2 --frames " + std::to_string(frame) +
                                         " --size 480x480 --out " + dir + "/" + pose);
        ASSERT_EQ(render.exitCode, 0) << render.output;
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%04d.png", frame);
        const Png offline = readPng(dir + "/" + pose + name);
        ASSERT_EQ(offline.width, 480);
        ASSERT_GE(offline.height, 480);
        // render labels each panel in a strip above it: the picture is its bottom 480 rows.
        const double iou = intersectionOverUnion(silhouette(shown, 0), silhouette(offline, offline.height - 480));
        if (frame == frames - 1) EXPECT_GT(iou, 0.995) << "the window against the offline picture of its pose";
        else EXPECT_LT(iou, 0.99) << "the rest pose looks different: the comparison can fail";
    }
}

TEST_F(CliLive, WindowOptionsAreCheckedAndAMissingDisplayIsNamed) {
    const std::string live = "live --rig " + dir + "/rig.json --listen " + url + " --timeout 1 --out " + dir + "/w.pc2 ";
    auto run = runFacedrive(live + "--window-capture " + dir + "/shown.png");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("--window-capture needs --window"), std::string::npos) << run.output;
    run = runFacedrive(live + "--window --window-size 10x10");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("--window-size"), std::string::npos) << run.output;
    run = runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(FACEDRIVE_CLI_PATH) + " " + live + "--window");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("no display"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(dir + "/w.pc2")) << "no half-written recording";
}

TEST_F(CliLive, BadAddressesAreErrorsThatNameTheOption) {
    auto run = runFacedrive("live --rig " + dir + "/rig.json --listen udp://nowhere:9 --timeout 1");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("--listen: "), std::string::npos) << run.output;
    run = runFacedrive("stream " + dir + "/capture.csv --to tcp://127.0.0.1:9");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("--to: "), std::string::npos) << run.output;
    run = runFacedrive("live --rig " + dir + "/rig.json --listen " + url + " --one-euro 0,1 --timeout 1");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("--one-euro"), std::string::npos) << run.output;
    run = runFacedrive("live --rig " + dir + "/rig.json --listen " + url + " --out " + dir + "/x.mdd --timeout 1");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_FALSE(fs::exists(dir + "/x.mdd"));
}

}  // namespace
}  // namespace fd::test
