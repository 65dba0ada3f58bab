// A live recording as its file stands at any moment: valid after every flush, its marker
// beside it until finished; after a write fails (the file size limit standing in for a
// full disk), readable with every sample it flushed, later writes refused.
#include <facedrive/io/point_cache_recording.h>

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <vector>

#include <unistd.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <facedrive/io/point_cache.h>

namespace fd {
namespace {

namespace fs = std::filesystem;

std::vector<float> sample(int points, int k) {
    std::vector<float> s(static_cast<size_t>(points) * 3);
    for (size_t i = 0; i < s.size(); ++i) s[i] = static_cast<float>(k * 1000 + i);
    return s;
}

fs::path tempPath(const std::string& name) { return fs::temp_directory_path() / ("facedrive_recording_" + name + "_" + std::to_string(::getpid()) + ".pc2"); }

TEST(PointCacheRecording, EveryFlushLeavesAValidFileAndFinishRemovesTheMarker) {
    const fs::path path = tempPath("flush");
    auto recording = PointCacheRecording::open(path.string(), 5, 0.0);  // a flush after every sample
    ASSERT_TRUE(recording.ok()) << recording.error().message;
    EXPECT_TRUE(fs::exists(PointCacheRecording::markerPath(path.string())));
    for (int k = 0; k < 4; ++k) {
        ASSERT_TRUE(recording->write(sample(5, k).data()).ok());
        auto read = readPointCache(path.string());  // as a reader sees it mid-take
        ASSERT_TRUE(read.ok()) << read.error().message;
        ASSERT_EQ(read->samples.size(), static_cast<size_t>(k + 1));
        EXPECT_EQ(read->samples[k], sample(5, k));
        auto status = inspectPointCache(path.string());
        ASSERT_TRUE(status.ok());
        EXPECT_TRUE(status->interrupted);  // not finished: a crash now would leave it so
    }
    ASSERT_TRUE(recording->finish().ok());
    EXPECT_FALSE(fs::exists(PointCacheRecording::markerPath(path.string())));
    auto status = inspectPointCache(path.string());
    ASSERT_TRUE(status.ok());
    EXPECT_FALSE(status->interrupted);
    EXPECT_EQ(status->headerSamples, 4);
    EXPECT_EQ(status->wholeSamples, 4);
    fs::remove(path);
}

TEST(PointCacheRecording, AFailedWriteKeepsWhatWasFlushedReadable) {
    const fs::path path = tempPath("full");
    constexpr int kPoints = 100;  // 1200 bytes a sample
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {  // the file may not grow past 32 + 3.5 samples: the fourth write fails
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit{32 + 3 * 1200 + 600, RLIM_INFINITY};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        auto recording = PointCacheRecording::open(path.string(), kPoints, 0.0);
        if (!recording) ::_exit(10);
        for (int k = 0; k < 3; ++k)
            if (!recording->write(sample(kPoints, k).data())) ::_exit(11);
        if (recording->write(sample(kPoints, 3).data())) ::_exit(12);  // must fail
        if (recording->write(sample(kPoints, 4).data())) ::_exit(13);  // and stay failed
        ::_exit(recording->finish() ? 0 : 14);                         // the failure was reported once; finishing keeps what was flushed
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 0);
    auto read = readPointCache(path.string());
    ASSERT_TRUE(read.ok()) << read.error().message;
    ASSERT_EQ(read->samples.size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(read->samples[k], sample(kPoints, k));
    auto inspected = inspectPointCache(path.string());
    ASSERT_TRUE(inspected.ok());
    EXPECT_EQ(inspected->wholeSamples, 3);  // the partial sample cut off
    EXPECT_EQ(inspected->partialBytes, 0);
    EXPECT_FALSE(fs::exists(PointCacheRecording::markerPath(path.string())));
    fs::remove(path);
}

}  // namespace
}  // namespace fd
