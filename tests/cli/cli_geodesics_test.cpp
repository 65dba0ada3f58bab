// `facedrive geodesics` and `facedrive info` end to end, including bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/toolkit/procedural_mesh.h>
#include "cli/cli_runner.h"

namespace fd::test {
namespace {

namespace fs = std::filesystem;

class CliGeodesics : public ::testing::Test {
protected:
    void SetUp() override {
        dir = makeTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
        const Mesh grid = toolkit::makeGrid(10, 10, 1.0, 1.0);
        writeText(dir + "/grid.obj", formatObj(grid.vertices, grid.triangles));
        out = dir + "/d.csv";
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::string dir, out;
};

TEST_F(CliGeodesics, WritesOneRowPerVertexAndOneColumnPerSource) {
    const auto run = runFacedrive("geodesics --mesh " + dir + "/grid.obj --from 0,60 --out " + out);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const std::string csv = readText(out);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 121);
    EXPECT_EQ(csv.substr(0, 2), "0,");  // vertex 0 is source 0
}

TEST_F(CliGeodesics, InfoReportsBoundaryLoops) {
    const Mesh slit = toolkit::makeSlitGrid(10, 10, 1.0, 1.0, 4);
    writeText(dir + "/slit.obj", formatObj(slit.vertices, slit.triangles));
    const auto run = runFacedrive("info " + dir + "/slit.obj");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("boundary loops:   2"), std::string::npos) << run.output;
}

TEST_F(CliGeodesics, ConvertRoundTripsCapturesThroughTrcAndCsv) {
    writeText(dir + "/in.csv", "frame,time_s,A_X,A_Y,A_Z,B_X,B_Y,B_Z\n0,0,1,2,3,4,5,6\n1,0.5,1.5,2,3,,,\n");
    ASSERT_EQ(runFacedrive("convert " + dir + "/in.csv " + dir + "/mid.trc").exitCode, 0);
    const auto back = runFacedrive("convert " + dir + "/mid.trc " + dir + "/out.csv");
    ASSERT_EQ(back.exitCode, 0) << back.output;
    const auto info = runFacedrive("info --json " + dir + "/out.csv");
    ASSERT_EQ(info.exitCode, 0) << info.output;
    EXPECT_NE(info.output.find("\"markers\":2,\"frames\":2,\"first_frame\":0,\"rate_hz\":2"), std::string::npos) << info.output;
    EXPECT_NE(info.output.find("\"missing_samples\":1"), std::string::npos) << info.output;
    EXPECT_NE(readText(dir + "/out.csv").find("1,0.5,1.5,2,3,,,"), std::string::npos) << readText(dir + "/out.csv");
    const auto bad = runFacedrive("convert " + dir + "/in.csv " + dir + "/out.pc2");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.output.find("can write captures as .csv or .trc"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir + "/out.pc2"));
}

struct BadCase {
    const char* name;
    const char* obj;   // written to bad.obj unless null
    const char* args;  // {dir} is replaced
    const char* message;
};

class CliGeodesicsRejects : public CliGeodesics, public ::testing::WithParamInterface<BadCase> {};

TEST_P(CliGeodesicsRejects, WithMessageAndNoOutput) {
    const BadCase& c = GetParam();
    if (c.obj) writeText(dir + "/bad.obj", c.obj);
    std::string args = c.args;
    for (size_t at; (at = args.find("{dir}")) != std::string::npos;) args.replace(at, 5, dir);
    const auto run = runFacedrive(args + " --out " + out);
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(out));
    for (const auto& entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << "temporary left: " << entry.path();
}

INSTANTIATE_TEST_SUITE_P(BadInput, CliGeodesicsRejects,
                         ::testing::Values(BadCase{"garbage", "v 0 0 0\nv 1 0 zz\n", "geodesics --mesh {dir}/bad.obj --from 0",
                                                   "bad.obj:2: invalid vertex coordinate 'zz'"},
                                           BadCase{"index", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "geodesics --mesh {dir}/bad.obj --from 0",
                                                   "bad.obj:4: face index 9 out of range"},
                                           BadCase{"empty", "", "geodesics --mesh {dir}/bad.obj --from 0", "bad.obj: no vertices"},
                                           BadCase{"directory", nullptr, "geodesics --mesh {dir} --from 0", "is a directory"},
                                           BadCase{"missing", nullptr, "geodesics --mesh {dir}/none.obj --from 0", "none.obj: cannot open for reading"},
                                           BadCase{"source", nullptr, "geodesics --mesh {dir}/grid.obj --from 3,121",
                                                   "--from: vertex 121 out of range (mesh has 121 vertices, 0-based)"},
                                           BadCase{"source_text", nullptr, "geodesics --mesh {dir}/grid.obj --from 3,x", "--from: 'x' is not a vertex index"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(CliGeodesics, UnwritableOutputLeavesNothing) {
    const auto run = runFacedrive("geodesics --mesh " + dir + "/grid.obj --from 0 --out " + dir + "/no/such/dir/d.csv");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("cannot open for writing"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace fd::test
