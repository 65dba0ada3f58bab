// PC2 writing and reading.
#include <facedrive/io/point_cache.h>

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fd {
namespace {

std::string tempPath(const char* name) { return (std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name)).string(); }

TEST(PointCache, WritesBlenderCompatibleHeaderAndSamples) {
    const std::string path = tempPath("facedrive_pc_test.pc2");
    auto w = PointCacheWriter::open(path, 2, 3);
    ASSERT_TRUE(w.ok());
    for (int k = 0; k < 3; ++k) {
        const float p[6] = {float(k), 1, 2, 3, 4, float(-k)};
        w->write(p);
    }
    ASSERT_TRUE(w->finish().ok());
    std::ifstream in(path, std::ios::binary);
    char header[32];
    in.read(header, 32);
    EXPECT_EQ(std::memcmp(header, "POINTCACHE2\0", 12), 0);
    float start, rate;
    std::memcpy(&start, header + 20, 4);
    std::memcpy(&rate, header + 24, 4);
    EXPECT_EQ(start, 0.0f);
    EXPECT_EQ(rate, 1.0f);  // frames per sample, not Hz
    EXPECT_EQ(std::filesystem::file_size(path), 32u + 3 * 2 * 12);
    auto cache = readPointCache(path);
    ASSERT_TRUE(cache.ok());
    EXPECT_EQ(cache->pointCount, 2);
    ASSERT_EQ(cache->samples.size(), 3u);
    EXPECT_EQ(cache->samples[2][0], 2.0f);
    EXPECT_EQ(cache->samples[2][5], -2.0f);
}

TEST(PointCache, UnfinishedWriterLeavesNoFile) {
    const std::string path = tempPath("facedrive_pc_unfinished.pc2");
    std::filesystem::remove(path);
    {
        auto w = PointCacheWriter::open(path, 2, 3);
        ASSERT_TRUE(w.ok());
        const float p[6] = {};
        w->write(p);
        EXPECT_FALSE(w->finish().ok());  // 1 of 3 samples
    }
    EXPECT_FALSE(std::filesystem::exists(path));
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
        EXPECT_NE(e.path().string().rfind(path + ".tmp", 0), 0u) << "temporary left: " << e.path();
}

TEST(PointCache, RejectsBadFiles) {
    const std::string path = tempPath("facedrive_pc_bad.pc2");
    std::ofstream(path, std::ios::binary) << "POINTCACHE";
    EXPECT_NE(readPointCache(path).error().message.find("truncated PC2 header"), std::string::npos);
    std::ofstream(path, std::ios::binary) << std::string(32, 'x');
    EXPECT_NE(readPointCache(path).error().message.find("bad magic"), std::string::npos);
}

}  // namespace
}  // namespace fd
