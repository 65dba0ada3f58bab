// Making a rig from a capture.
#include <facedrive/capture/rig_fitting.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include <facedrive/toolkit/demo_face.h>
#include "support/lab_capture.h"

namespace fd {
namespace {

void expectRecovers(const toolkit::DemoFace& face, const MarkerSet& capture, const RigFitOptions& options, double scale) {
    auto fit = fitMarkersToMesh(face.mesh, capture, options, "demo");
    ASSERT_TRUE(fit.ok()) << fit.error().message;
    ASSERT_EQ(fit->features.size(), face.features.size());
    for (size_t i = 0; i < face.features.size(); ++i) {
        EXPECT_EQ(fit->features[i].name, face.features[i].name);
        EXPECT_EQ(fit->features[i].vertex, face.features[i].vertex) << face.features[i].name;
        EXPECT_LT(fit->residuals[i], 1e-6);
    }
    EXPECT_NEAR(fit->transform.scale, scale, 1e-9);
    EXPECT_TRUE(fit->offSkin.empty());
}

TEST(RigFitting, LandmarksRecoverAScaledAndMovedActor) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(60);
    const MarkerSet capture = toolkit::makeDemoCapture(face, 3);  // 8% larger, elsewhere; frame 0 has no head motion
    RigFitOptions options;
    for (int i : {0, 20, 35}) options.landmarks.emplace_back(face.features[i].name, face.features[i].vertex);
    expectRecovers(face, capture, options, 1.0 / 1.08);
}

TEST(RigFitting, SearchRecoversALabCaptureOnASeamedHead) {
    // A Z-up lab capture in millimetres, the subject facing a diagonal, a headband off the
    // skin; the mesh cut along a seam. No landmarks.
    const toolkit::DemoFace face = toolkit::makeDemoFace(60);
    test::LabCaptureTruth truth;
    const MarkerSet capture = test::makeLabCapture(face, 5, 0.0, truth);
    std::vector<int> copyOf;
    const Mesh seamed = test::cutAlongSeam(face.mesh, copyOf);
    RigFitOptions options;
    options.unitScale = 0.1;  // mm -> cm, as the files say
    options.captureUp = capture.upAxis;
    auto fit = fitMarkersToMesh(seamed, capture, options, "lab.c3d");
    ASSERT_TRUE(fit.ok()) << fit.error().message;

    // The transform is the lab's, undone (the head is at rest in frame 0).
    const Eigen::Matrix3d expectedRotation = truth.labFromFace.rotation.transpose();
    EXPECT_LT((fit->transform.rotation - expectedRotation).norm(), 1e-6) << fit->transform.rotation;
    EXPECT_NEAR(fit->transform.scale * options.unitScale * truth.labFromFace.scale, 1.0, 1e-6);
    // Every feature on its own vertex (or that vertex's seam twin), the band set aside.
    ASSERT_EQ(fit->features.size(), face.features.size());
    const int nv = face.mesh.vertexCount();
    for (size_t i = 0; i < face.features.size(); ++i) {
        EXPECT_EQ(fit->features[i].name, face.features[i].name);
        const int v = fit->features[i].vertex;
        EXPECT_EQ(v < nv ? v : copyOf[v - nv], face.features[i].vertex) << face.features[i].name;
        EXPECT_LT(fit->residuals[i], 1e-6);
    }
    EXPECT_EQ(fit->offSkin, truth.band);
}

TEST(RigFitting, RefusesACloudThatIsNoFace) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(40);
    MarkerSet capture;
    std::mt19937 random(3);
    std::uniform_real_distribution<double> uniform(-10.0, 10.0);
    capture.positions.resize(1, 3 * 30);
    for (int i = 0; i < 30; ++i) {
        capture.labels.push_back("R" + std::to_string(i));
        for (int c = 0; c < 3; ++c) capture.positions(0, 3 * i + c) = uniform(random);
    }
    auto fit = fitMarkersToMesh(face.mesh, capture, {}, "random.csv");
    ASSERT_FALSE(fit.ok()) << fit->features.size() << " features";
    EXPECT_NE(fit.error().message.find("random.csv: the markers of frame 0 do not fit the mesh"), std::string::npos) << fit.error().message;
    EXPECT_EQ(fit.error().option, "landmarks");  // the option to give: the command line says --landmarks
}

TEST(RigFitting, LandmarkPointsAreSnappedToTheSurface) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(60);
    const MarkerSet capture = toolkit::makeDemoCapture(face, 1);
    RigFitOptions options;
    for (int i : {0, 20, 35}) {  // points picked slightly off the skin, as in a 3D tool
        const Eigen::Vector3d p = face.mesh.vertices.row(face.features[i].vertex).transpose() + Eigen::Vector3d(0.01, -0.01, 0.02);
        options.landmarks.emplace_back(face.features[i].name, p);
    }
    expectRecovers(face, capture, options, 1.0 / 1.08);
}

TEST(RigFitting, RefusesTwoMarkersOnOneVertex) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(30);
    MarkerSet capture = toolkit::makeDemoCapture(face, 1);
    capture.labels.push_back("Twin");
    Eigen::MatrixXd positions(1, capture.positions.cols() + 3);
    positions << capture.positions, capture.positions.block<1, 3>(0, 0) + Eigen::RowVector3d(0.01, 0, 0);
    capture.positions = positions;
    auto fit = fitMarkersToMesh(face.mesh, capture, {}, "twin.csv");
    ASSERT_FALSE(fit.ok());
    EXPECT_NE(fit.error().message.find("twin.csv: markers 'ForeHead_M' and 'Twin' both land on vertex"), std::string::npos) << fit.error().message;
}

TEST(RigFitting, LandmarkErrorsNameTheProblem) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(30);
    const MarkerSet capture = toolkit::makeDemoCapture(face, 1);
    RigFitOptions few;
    few.landmarks = {{"ForeHead_M", 1}, {"Chin_M", 2}};
    EXPECT_NE(fitMarkersToMesh(face.mesh, capture, few, "c").error().message.find("at least 3"), std::string::npos);
    RigFitOptions unknown;
    unknown.landmarks = {{"ForeHead_M", 1}, {"Chin_M", 2}, {"Nope", 3}};
    EXPECT_NE(fitMarkersToMesh(face.mesh, capture, unknown, "c").error().message.find("no marker 'Nope'"), std::string::npos);
}

}  // namespace
}  // namespace fd
