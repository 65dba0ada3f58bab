// OBJ parsing: order kept, polygon and index forms, errors naming file and line.
#include <facedrive/mesh/obj_reader.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fd {
namespace {

TEST(ObjReader, KeepsVertexOrderAndFanTriangulates) {
    const std::string text =
        "# comment\n"
        "v 0 0 0\nv 1 0 0\nvt 0 0\nv 1 1 0\nvn 0 0 1\nv 0 1 0\nv 9 9 9\n"
        "f 1/1/1 2/1/1 3/1/1 4/1/1\n"  // quad -> 2 triangles
        "f -5//1 -1//1 -4//1\n";       // negative: relative to the 5 vertices so far
    auto obj = parseObj(text, "mem.obj");
    ASSERT_TRUE(obj.ok()) << obj.error().message;
    const Mesh& m = obj->mesh;
    ASSERT_EQ(m.vertexCount(), 5);
    EXPECT_EQ(m.vertices(4, 0), 9.0);
    ASSERT_EQ(m.triangleCount(), 3);
    EXPECT_EQ(m.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
    EXPECT_EQ(m.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
    EXPECT_EQ(m.triangles.row(2), Eigen::RowVector3i(0, 4, 1));
    EXPECT_EQ(obj->source.triangleLine[2], 10);
    EXPECT_EQ(obj->source.vertexLine[4], 8);
}

struct BadObj {
    const char* text;
    const char* message;
};

class ObjReaderRejects : public ::testing::TestWithParam<BadObj> {};

TEST_P(ObjReaderRejects, NamingFileLineAndProblem) {
    auto obj = parseObj(GetParam().text, "bad.obj");
    ASSERT_FALSE(obj.ok());
    EXPECT_NE(obj.error().message.find(GetParam().message), std::string::npos) << obj.error().message;
}

INSTANTIATE_TEST_SUITE_P(Malformed, ObjReaderRejects,
                         ::testing::Values(BadObj{"v 0 0 0\nv 1 x 0\n", "bad.obj:2: invalid vertex coordinate 'x'"},
                                           BadObj{"v 0 0 0\nv 1 0\n", "bad.obj:2: vertex needs 3 coordinates"},
                                           BadObj{"v 0 0 inf\n", "bad.obj:1: non-finite vertex coordinate"},
                                           BadObj{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "bad.obj:4: face index 4 out of range"},
                                           BadObj{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "bad.obj:4: face index -4 out of range"},
                                           BadObj{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "bad.obj:4: face needs at least 3 vertices"},
                                           BadObj{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "bad.obj:4: invalid face index '0'"},
                                           BadObj{"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3.5\n", "invalid face index '3.5'"}, BadObj{"", "no vertices"},
                                           BadObj{"v 0 0 0\n", "no faces"}));

TEST(ObjReader, MissingFileAndDirectory) {
    auto missing = readObj("/nonexistent/face.obj");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("/nonexistent/face.obj: cannot open"), std::string::npos);
    auto dir = readObj(std::filesystem::temp_directory_path().string());
    ASSERT_FALSE(dir.ok());
    EXPECT_NE(dir.error().message.find("is a directory"), std::string::npos);
}

TEST(ObjReader, FormatObjRoundTrips) {
    Eigen::MatrixX3d v(3, 3);
    v << 0.1, 0.2, 0.3, 1.0 / 3.0, 0, 0, 0, 1, 0;
    Eigen::MatrixX3i f(1, 3);
    f << 0, 1, 2;
    auto obj = parseObj(formatObj(v, f), "round.obj");
    ASSERT_TRUE(obj.ok());
    EXPECT_NEAR(obj->mesh.vertices(1, 0), 1.0 / 3.0, 1e-8);
    EXPECT_EQ(obj->mesh.triangles, f);
}

}  // namespace
}  // namespace fd
