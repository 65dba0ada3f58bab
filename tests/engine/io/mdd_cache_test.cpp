// MDD caches read back byte by byte: big-endian counts, frame times, positions.
#include <facedrive/io/mdd_cache.h>

#include <unistd.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fd {
namespace {

/// The 32-bit big-endian word at `offset`, as T.
template <class T>
T bigEndianAt(const std::string& bytes, size_t offset) {
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data() + offset);
    const std::uint32_t bits = (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | b[3];
    T value;
    std::memcpy(&value, &bits, 4);
    return value;
}

TEST(MddCache, HoldsCountsTimesAndPositionsBigEndian) {
    const std::string path = (std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_cache.mdd")).string();
    auto writer = MddWriter::open(path, 2, 3, 24.0);
    ASSERT_TRUE(writer.ok()) << writer.error().message;
    for (int k = 0; k < 3; ++k) {
        const float points[6] = {float(k), 1.5f, -2.0f, 0.25f, float(10 * k), 3.0f};
        writer->write(points);
    }
    ASSERT_TRUE(writer->finish().ok());
    std::stringstream text;
    text << std::ifstream(path, std::ios::binary).rdbuf();
    const std::string bytes = text.str();
    std::filesystem::remove(path);
    ASSERT_EQ(bytes.size(), 8u + 3 * 4 + 3 * 2 * 12);
    EXPECT_EQ(bigEndianAt<std::int32_t>(bytes, 0), 3);
    EXPECT_EQ(bigEndianAt<std::int32_t>(bytes, 4), 2);
    for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(bigEndianAt<float>(bytes, 8 + 4 * k), float(k / 24.0));
    const size_t frame2 = 8 + 12 + 2 * 24;
    EXPECT_FLOAT_EQ(bigEndianAt<float>(bytes, frame2), 2.0f);
    EXPECT_FLOAT_EQ(bigEndianAt<float>(bytes, frame2 + 16), 20.0f);
    EXPECT_FLOAT_EQ(bigEndianAt<float>(bytes, frame2 + 8), -2.0f);
}

TEST(MddCache, NeedsARateAndEveryFrame) {
    const std::string path = (std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_short.mdd")).string();
    auto noRate = MddWriter::open(path, 2, 3, 0.0);
    ASSERT_FALSE(noRate.ok());
    EXPECT_NE(noRate.error().message.find("needs a positive one"), std::string::npos);
    auto writer = MddWriter::open(path, 1, 2, 30.0);
    ASSERT_TRUE(writer.ok());
    const float point[3] = {0, 0, 0};
    writer->write(point);
    EXPECT_FALSE(writer->finish().ok());  // one frame of two
    EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace fd
