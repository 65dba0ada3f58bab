// `facedrive view` in a real browser: the page written for the demo's .glb, served by the
// test's own HTTP server (python3's http.server on the loopback), loaded in headless
// Chromium (WebGL through SwiftShader): no console messages, and its canvas at frame K
// has the silhouette of `facedrive render`'s picture of frame K.
#include <gtest/gtest.h>

#include <unistd.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "cli/cli_runner.h"
#include "cli/png_file.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

int freeLoopbackPort() {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    int port = 0;
    if (::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 && ::getsockname(s, reinterpret_cast<sockaddr*>(&address), &length) == 0)
        port = ntohs(address.sin_port);
    ::close(s);
    return port;
}

bool accepts(int port) {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool connected = ::connect(s, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
    ::close(s);
    return connected;
}

/// Foreground of a picture: pixels away from the colour of its top-left corner.
std::vector<bool> silhouette(const Png& image, int top, int size) {
    std::vector<bool> mask(static_cast<size_t>(size) * size);
    const uint8_t* background = image.at(0, top);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const uint8_t* p = image.at(x, top + y);
            int far = 0;
            for (int c = 0; c < 3; ++c) far = std::max(far, std::abs(int(p[c]) - int(background[c])));
            mask[static_cast<size_t>(y) * size + x] = far > 24;
        }
    return mask;
}

class CliView : public ::testing::Test {
protected:
    void SetUp() override {
        dir = makeTempDir(std::string("view_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        ASSERT_EQ(runFacedrive("demo --quiet --frames 40 --out " + dir).exitCode, 0);
        const std::string animate = "animate --quiet --rig " + dir + "/rig.json --mocap " + dir + "/capture.csv --out ";
        ASSERT_EQ(runFacedrive(animate + dir + "/face.glb").exitCode, 0);
        ASSERT_EQ(runFacedrive(animate + dir + "/face.pc2").exitCode, 0);
    }
    void TearDown() override {
        if (server > 0) runCommand("kill " + std::to_string(server));
        fs::remove_all(dir);
    }
    /// Serves `folder` on a free loopback port; returns the port.
    int serve(const std::string& folder) {
        const int port = freeLoopbackPort();
        const CliRun started =
            runCommand("python3 -m http.server " + std::to_string(port) + " --bind 127.0.0.1 --directory " + folder + " > /dev/null 2>&1 & echo $!");
        server = std::atoi(started.output.c_str());
        for (int k = 0; k < 100 && !accepts(port); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
        EXPECT_TRUE(accepts(port)) << "python3 -m http.server did not start";
        return port;
    }
    /// Headless Chromium on `url` with `what` (--dump-dom, or --screenshot=FILE).
    CliRun chromium(const std::string& url, const std::string& what, int size) {
        return runCommand(
            "chromium --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --enable-logging=stderr --v=0 "
            "--user-data-dir=" +
            dir + "/profile --window-size=" + std::to_string(size) + "," + std::to_string(size) + " --virtual-time-budget=10000 " + what + " '" + url +
            "' 2>&1");
    }
    std::string dir;
    int server = 0;
};

TEST_F(CliView, ThePageShowsFrameKAsTheRendererDoesWithNoConsoleMessages) {
    ASSERT_EQ(runCommand("command -v chromium").exitCode, 0) << "Debian's chromium is not installed (scripts/install_deps.sh tests installs it)";
    const auto view = runFacedrive("view " + dir + "/face.glb --out " + dir + "/page");
    ASSERT_EQ(view.exitCode, 0) << view.output;
    EXPECT_NE(view.output.find("three.js 0.170.0"), std::string::npos) << view.output;
    const int port = serve(dir + "/page");
    const int size = 320, frame = 25;
    const std::string url = "http://127.0.0.1:" + std::to_string(port) + "/index.html?frame=" + std::to_string(frame) + "&bare";

    const CliRun dom = chromium(url, "--dump-dom", size);
    ASSERT_EQ(dom.exitCode, 0) << dom.output;
    EXPECT_NE(dom.output.find("data-state=\"ready\""), std::string::npos) << dom.output;
    EXPECT_NE(dom.output.find("ready: 40 frames"), std::string::npos) << dom.output;
    EXPECT_EQ(dom.output.find(":CONSOLE"), std::string::npos) << dom.output;
    EXPECT_EQ(dom.output.find("Uncaught"), std::string::npos) << dom.output;

    const CliRun shot = chromium(url, "--screenshot=" + dir + "/browser.png", size);
    ASSERT_EQ(shot.exitCode, 0) << shot.output;
    const auto render = runFacedrive("render --rig " + dir + "/rig.json --anim " + dir + "/face.pc2 --frames " + std::to_string(frame) + " --size " +
                                     std::to_string(size) + "x" + std::to_string(size) + " --out " + dir + "/ours");
    ASSERT_EQ(render.exitCode, 0) << render.output;
    const Png browser = readPng(dir + "/browser.png"), ours = readPng(dir + "/ours/frame_0025.png");
    ASSERT_EQ(browser.width, size);
    ASSERT_EQ(browser.height, size);
    ASSERT_EQ(ours.width, size);
    ASSERT_GT(ours.height, size);  // the frame's label sits above the panel
    const std::vector<bool> a = silhouette(browser, 0, size), b = silhouette(ours, ours.height - size, size);
    long both = 0, either = 0, face = 0;
    for (size_t i = 0; i < a.size(); ++i) both += a[i] && b[i], either += a[i] || b[i], face += b[i];
    ASSERT_GT(face, static_cast<long>(a.size() / 5)) << "our picture shows no face";
    const double overlap = double(both) / double(either);
    RecordProperty("silhouette_overlap", std::to_string(overlap));
    EXPECT_GE(overlap, 0.97) << "silhouette overlap (intersection over union) " << overlap;
}

TEST_F(CliView, RefusesWhatIsNotAGlbAndAFolderInUseAndWritesNothing) {
    const auto notGlb = runFacedrive("view " + dir + "/rig.json --out " + dir + "/page");
    EXPECT_EQ(notGlb.exitCode, 1);
    EXPECT_NE(notGlb.output.find("rig.json: not a glTF binary"), std::string::npos) << notGlb.output;
    const std::string glb = readText(dir + "/face.glb");
    writeText(dir + "/cut.glb", glb.substr(0, glb.size() / 2));
    const auto cut = runFacedrive("view " + dir + "/cut.glb --out " + dir + "/page");
    EXPECT_EQ(cut.exitCode, 1);
    EXPECT_NE(cut.output.find("(truncated?)"), std::string::npos) << cut.output;
    EXPECT_FALSE(fs::exists(dir + "/page"));
    fs::create_directories(dir + "/used");
    writeText(dir + "/used/keep.txt", "mine");
    const auto used = runFacedrive("view " + dir + "/face.glb --out " + dir + "/used");
    EXPECT_EQ(used.exitCode, 1);
    EXPECT_NE(used.output.find("exists and is not an empty folder"), std::string::npos) << used.output;
    EXPECT_EQ(readText(dir + "/used/keep.txt"), "mine");
    EXPECT_FALSE(fs::exists(dir + "/used/index.html"));
}

}  // namespace
}  // namespace fd::test
