// Finding the markers that move with the skull.
#include <facedrive/capture/rigid_markers.h>

#include <facedrive/capture/capture_plan.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/io/rig_file.h>

#include <gtest/gtest.h>

#include <algorithm>

#include <facedrive/toolkit/demo_face.h>
#include "support/lab_capture.h"

namespace fd {
namespace {

TEST(RigidMarkers, FindsTheHeadbandAndTheStillSkinDespiteGapsAndHeadMotion) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(30);
    test::LabCaptureTruth truth;
    const MarkerSet capture = test::makeLabCapture(face, 80, 0.03, truth);
    RigidSetOptions options;
    options.tolerance = 2.0;  // mm, the capture's units
    auto set = findRigidMarkers(capture, options, "lab.c3d");
    ASSERT_TRUE(set.ok()) << set.error().message;
    std::vector<std::string> found;
    for (int m : set->markers) found.push_back(capture.labels[m]);
    for (const auto& band : truth.band) EXPECT_NE(std::find(found.begin(), found.end(), band), found.end()) << band;
    // Nothing that the performance moves: its motion over the take, in mm.
    for (int m : set->markers) {
        if (m >= static_cast<int>(face.features.size())) continue;
        double moved = 0;
        for (double t = 0; t <= 1.0; t += 0.01) moved = std::max(moved, 10.0 * toolkit::demoFeatureMotion(face, t).row(m).norm());
        EXPECT_LE(moved, options.tolerance) << capture.labels[m] << " moves " << moved << " mm yet was taken as rigid";
    }
    EXPECT_LE(set->spread, options.tolerance);
    EXPECT_GE(found.size(), 6u);  // the band and the forehead, temples and nose bridge
}

TEST(RigidMarkers, NoRigidTripleIsAnErrorThatSaysWhatToDo) {
    MarkerSet capture;
    capture.labels = {"A", "B", "C", "D"};
    capture.positions.resize(50, 12);
    for (int k = 0; k < 50; ++k)
        for (int m = 0; m < 4; ++m) capture.positions.block<1, 3>(k, 3 * m) = Eigen::RowVector3d(m * 10.0 + (m % 2 ? k : 0), m * m, k * m * 0.5);
    RigidSetOptions options;
    options.tolerance = 1.0;
    auto set = findRigidMarkers(capture, options, "drift.csv");
    ASSERT_FALSE(set.ok());
    EXPECT_NE(set.error().message.find("drift.csv: no three markers keep their distances within 1"), std::string::npos) << set.error().message;
    EXPECT_EQ(set.error().option, "stabilize");  // the option to change: the command line says --stabilize
}

// The head's motion against what the stabilisation markers do on their own: facecap_dev's
// performance head-local (its rig's four stabilisers move with the face, 0.29 mm at most)
// and the same performance with the recorded head motion (11 degrees, 3.6 cm).
TEST(HeadMotion, AStillHeadDoesNotMoveAndAMovingOneDoes) {
    const std::string dir = std::string(FACEDRIVE_SHARED_DATA) + "/facecap_dev/";
    auto still = readMocap(dir + "markers.csv"), posed = readMocap(dir + "markers_posed.csv");
    auto rig = readRigFile(dir + "rig.json");
    if (!still || !posed || !rig) GTEST_SKIP() << "no shared data";
    const auto columns = [&](const MarkerSet& take) {
        std::vector<int> out;
        for (const auto& label : rig->stabilize) out.push_back(take.markerIndex(label));
        return out;
    };
    const HeadMotion stillHead = measureHeadMotion(*still, columns(*still), 0), movingHead = measureHeadMotion(*posed, columns(*posed), 0);
    EXPECT_EQ(stillHead.frames, still->frameCount());
    EXPECT_FALSE(stillHead.moves()) << stillHead.rigidMax << " rigidly, " << stillHead.residualMedian << " apart";
    EXPECT_TRUE(movingHead.moves()) << movingHead.rigidMax << " rigidly, " << movingHead.residualMedian << " apart";
    EXPECT_NEAR(movingHead.residualMedian, stillHead.residualMedian, 1e-3);  // the same expressions, whatever the head does
    // So by default the still take is left as captured, the moving one stabilised; named
    // markers are the user's call.
    auto choice = chooseStabilizers({}, rig->stabilize, *still, "markers.csv", "cm");
    ASSERT_TRUE(choice.ok());
    EXPECT_TRUE(choice->markers.empty()) << choice->text();
    EXPECT_NE(choice->how.find("the head does not move"), std::string::npos) << choice->how;
    choice = chooseStabilizers({}, rig->stabilize, *posed, "markers_posed.csv", "cm");
    ASSERT_TRUE(choice.ok());
    EXPECT_EQ(choice->markers.size(), 4u);
    StabilizationOptions named;
    named.mode = StabilizationOptions::Mode::Labels, named.labels = rig->stabilize;
    choice = chooseStabilizers(named, {}, *still, "markers.csv", "cm");
    ASSERT_TRUE(choice.ok());
    EXPECT_EQ(choice->markers.size(), 4u);
}

}  // namespace
}  // namespace fd
