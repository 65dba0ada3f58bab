// AtomicFolderWriter: a folder appears whole on commit, or not at all.
#include <facedrive/core/atomic_file.h>

#include <unistd.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fd {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

class AtomicFolder : public ::testing::Test {
protected:
    void SetUp() override { fs::create_directories(root); }
    void TearDown() override { fs::remove_all(root); }
    const fs::path root = fs::temp_directory_path() / ("facedrive_atomic_folder_" + std::to_string(::getpid()));
};

TEST_F(AtomicFolder, AppearsWholeOnCommitEvenGivenWithATrailingSlash) {
    const fs::path folder = root / "page";
    auto writer = AtomicFolderWriter::open(folder.string() + "/", "a test");
    ASSERT_TRUE(writer.ok()) << writer.error().message;
    ASSERT_TRUE(writer->write("index.html", "<html>").ok());
    ASSERT_TRUE(writer->write("three/addons/x.js", "x").ok());
    EXPECT_FALSE(fs::exists(folder));  // nothing shows before the commit
    ASSERT_TRUE(writer->commit().ok());
    EXPECT_EQ(readAll(folder / "index.html"), "<html>");
    EXPECT_EQ(readAll(folder / "three/addons/x.js"), "x");
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(root)) ++entries;
    EXPECT_EQ(entries, 1);  // no temporary left beside it
}

TEST_F(AtomicFolder, LeavesNothingWithoutACommitAndRefusesAFolderInUse) {
    {
        auto writer = AtomicFolderWriter::open((root / "gone").string(), "a test");
        ASSERT_TRUE(writer.ok());
        ASSERT_TRUE(writer->write("a.txt", "a").ok());
    }
    EXPECT_TRUE(fs::is_empty(root));
    fs::create_directories(root / "empty");
    auto replaced = AtomicFolderWriter::open((root / "empty").string(), "a test");
    ASSERT_TRUE(replaced.ok());
    ASSERT_TRUE(replaced->write("b.txt", "b").ok());
    ASSERT_TRUE(replaced->commit().ok());
    EXPECT_EQ(readAll(root / "empty/b.txt"), "b");
    auto inUse = AtomicFolderWriter::open((root / "empty").string(), "a test");
    ASSERT_FALSE(inUse.ok());
    EXPECT_NE(inUse.error().message.find("exists and is not an empty folder (a test needs a new or empty one)"), std::string::npos);
}

}  // namespace
}  // namespace fd
