// Smoothing, renaming and resampling of captures; OBJ sequences.
#include <facedrive/capture/marker_filters.h>
#include <facedrive/core/missing_samples.h>

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <facedrive/io/obj_sequence.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/toolkit/procedural_mesh.h>

namespace fd {
namespace {

TEST(MarkerFilters, SmoothingAveragesPresentSamplesAndKeepsGaps) {
    MarkerSet m;
    m.labels = {"A"};
    m.positions.resize(5, 3);
    m.positions << 0, 0, 0, 3, 0, 0, 0, 0, 0, NAN, NAN, NAN, 6, 0, 0;
    smoothMarkers(m, 1);
    EXPECT_DOUBLE_EQ(m.positions(0, 0), 1.5);  // (0 + 3) / 2 at the edge
    EXPECT_DOUBLE_EQ(m.positions(1, 0), 1.0);  // (0 + 3 + 0) / 3
    EXPECT_DOUBLE_EQ(m.positions(2, 0), 1.5);  // the missing neighbour is skipped
    EXPECT_TRUE(m.missing(3, 0));
    EXPECT_DOUBLE_EQ(m.positions(4, 0), 6.0);
}

TEST(MarkerFilters, RenamingRefusesCollisions) {
    MarkerSet m;
    m.labels = {"LBHD", "RBHD"};
    ASSERT_TRUE(renameMarkers(m, {{"LBHD", "ForeHead_L"}}, "c.c3d").ok());
    EXPECT_EQ(m.labels[0], "ForeHead_L");
    auto clash = renameMarkers(m, {{"RBHD", "ForeHead_L"}}, "c.c3d");
    ASSERT_FALSE(clash.ok());
    EXPECT_NE(clash.error().message.find("c.c3d: after the label map, markers 1 and 2 are both 'ForeHead_L'"), std::string::npos);
}

TEST(MarkerFilters, LabelMapFileErrors) {
    const std::string path = (std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_map.json")).string();
    std::ofstream(path) << R"({"A": 3})";
    EXPECT_NE(readLabelMap(path).error().message.find("label 'A' maps to 3, not a string"), std::string::npos);
    std::ofstream(path) << "[1]";
    EXPECT_NE(readLabelMap(path).error().message.find("a label map is a JSON object"), std::string::npos);
    std::ofstream(path) << R"({"A": "B"})";
    EXPECT_EQ(readLabelMap(path)->at("A"), "B");
    std::filesystem::remove(path);
}

TEST(MarkerFilters, ResamplingInterpolatesAndIntersectsPresence) {
    FeatureFrames f;
    for (int k = 0; k < 3; ++k) {
        f.positions.push_back(Eigen::MatrixX3d::Constant(2, 3, 10.0 * k));
        if (k == 2) f.positions.back().row(1).setConstant(kMissing);
    }
    const FeatureFrames r = resampleFeatureFrames(f, 30.0, 60.0);
    ASSERT_EQ(r.frameCount(), 5);  // 2/30 s at 60 Hz
    EXPECT_DOUBLE_EQ(r.positions[1](0, 0), 5.0);
    EXPECT_DOUBLE_EQ(r.positions[4](0, 2), 20.0);
    EXPECT_TRUE(isMissing(r.positions[4].row(1)));
    EXPECT_FALSE(isMissing(r.positions[2].row(1)));
    EXPECT_TRUE(isMissing(r.positions[3].row(1)));  // between a present and a missing frame
}

TEST(ObjSequence, AppearsWholeOrNotAtAll) {
    const auto dir = std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_seq");
    std::filesystem::remove_all(dir);
    const Mesh mesh = toolkit::makeGrid(2, 2, 1, 1);
    std::vector<float> p;
    for (int v = 0; v < mesh.vertexCount(); ++v)
        for (int c = 0; c < 3; ++c) p.push_back(static_cast<float>(mesh.vertices(v, c)));
    {
        auto w = ObjSequenceWriter::open(dir.string(), mesh.triangles);
        ASSERT_TRUE(w.ok());
        ASSERT_TRUE(w->write(p.data(), mesh.vertexCount()).ok());
    }  // abandoned: nothing left
    EXPECT_FALSE(std::filesystem::exists(dir));
    auto w = ObjSequenceWriter::open(dir.string(), mesh.triangles);
    ASSERT_TRUE(w.ok());
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(w->write(p.data(), mesh.vertexCount()).ok());
    ASSERT_TRUE(w->finish().ok());
    auto frame = readObj((dir / "frame_0002.obj").string());
    ASSERT_TRUE(frame.ok());
    EXPECT_EQ(frame->mesh.vertexCount(), mesh.vertexCount());
    EXPECT_FALSE(ObjSequenceWriter::open(dir.string(), mesh.triangles).ok());  // not empty any more
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fd
