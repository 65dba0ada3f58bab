// Making a rig from a capture.
#include <facedrive/capture/rig_fitting.h>

#include <gtest/gtest.h>

#include <cstdio>

#include <facedrive/toolkit/demo_face.h>

namespace fd {
namespace {

void expectRecovers(const DemoFace& face, const MarkerSet& capture, const RigFitOptions& options, double scale) {
    auto fit = fitMarkersToMesh(face.mesh, capture, options, "demo");
    ASSERT_TRUE(fit.ok()) << fit.error().message;
    ASSERT_EQ(fit->features.size(), face.features.size());
    for (size_t i = 0; i < face.features.size(); ++i) {
        EXPECT_EQ(fit->features[i].name, face.features[i].name);
        EXPECT_EQ(fit->features[i].vertex, face.features[i].vertex) << face.features[i].name;
        EXPECT_LT(fit->residuals[i], 1e-6);
    }
    EXPECT_NEAR(fit->transform.scale, scale, 1e-9);
}

TEST(RigFitting, LandmarksRecoverAScaledAndMovedActor) {
    const DemoFace face = makeDemoFace(60);
    const MarkerSet capture = makeDemoCapture(face, 3);  // 8% larger, elsewhere; frame 0 has no head motion
    RigFitOptions options;
    for (int i : {0, 20, 35}) options.landmarks.emplace_back(face.features[i].name, face.features[i].vertex);
    expectRecovers(face, capture, options, 1.0 / 1.08);
}

TEST(RigFitting, SharedAxesAndUnitsPlaceAMovedCaptureWithinAnEdge) {
    const DemoFace face = makeDemoFace(60);
    MarkerSet capture;
    capture.positions.resize(1, 3 * static_cast<Eigen::Index>(face.features.size()));
    for (size_t i = 0; i < face.features.size(); ++i) {
        capture.labels.push_back(face.features[i].name);
        capture.positions.block<1, 3>(0, 3 * i) = face.mesh.vertices.row(face.features[i].vertex) + Eigen::RowVector3d(12.0, 140.0, -30.0);
    }
    // Without landmarks the start is the markers' extent against the mesh's front, and a
    // point-to-surface fit slides slowly on a smooth face: close, not exact (hence --landmarks).
    auto fit = fitMarkersToMesh(face.mesh, capture, {}, "moved");
    ASSERT_TRUE(fit.ok()) << fit.error().message;
    const double edge = meanEdgeLength(face.mesh);
    int exact = 0;
    for (size_t i = 0; i < face.features.size(); ++i) {
        const double miss = (face.mesh.vertices.row(fit->features[i].vertex) - face.mesh.vertices.row(face.features[i].vertex)).norm();
        EXPECT_LT(miss, 1.5 * edge) << face.features[i].name;
        exact += fit->features[i].vertex == face.features[i].vertex;
    }
    std::printf("  %d of %zu markers on their own vertex\n", exact, face.features.size());
    EXPECT_DOUBLE_EQ(fit->transform.scale, 1.0);
}

TEST(RigFitting, RefusesTwoMarkersOnOneVertex) {
    const DemoFace face = makeDemoFace(30);
    MarkerSet capture = makeDemoCapture(face, 1);
    capture.labels.push_back("Twin");
    Eigen::MatrixXd positions(1, capture.positions.cols() + 3);
    positions << capture.positions, capture.positions.block<1, 3>(0, 0) + Eigen::RowVector3d(0.01, 0, 0);
    capture.positions = positions;
    auto fit = fitMarkersToMesh(face.mesh, capture, {}, "twin.csv");
    ASSERT_FALSE(fit.ok());
    EXPECT_NE(fit.error().message.find("twin.csv: markers 'ForeHead_M' and 'Twin' both land on vertex"), std::string::npos) << fit.error().message;
}

TEST(RigFitting, LandmarkErrorsNameTheProblem) {
    const DemoFace face = makeDemoFace(30);
    const MarkerSet capture = makeDemoCapture(face, 1);
    RigFitOptions few;
    few.landmarks = {{"ForeHead_M", 1}, {"Chin_M", 2}};
    EXPECT_NE(fitMarkersToMesh(face.mesh, capture, few, "c").error().message.find("at least 3"), std::string::npos);
    RigFitOptions unknown;
    unknown.landmarks = {{"ForeHead_M", 1}, {"Chin_M", 2}, {"Nope", 3}};
    EXPECT_NE(fitMarkersToMesh(face.mesh, capture, unknown, "c").error().message.find("no marker 'Nope'"), std::string::npos);
}

}  // namespace
}  // namespace fd
