// Cleaning a capture: each kind of tracker fault injected into a smooth synthetic take
// (a grid of markers on a moving, expressing face) is found where it was put, repaired,
// and nothing else is touched; the live cleaner agrees with the whole-take one.
#include <facedrive/capture/live_marker_cleaner.h>
#include <facedrive/capture/marker_cleaning.h>
#include <facedrive/capture/mocap_reader.h>
#include <facedrive/core/missing_samples.h>
#include <facedrive/geodesics/geodesics.h>
#include <facedrive/io/point_cache.h>
#include <facedrive/io/rig_file.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include <Eigen/Geometry>

namespace fd {
namespace {

constexpr int kFrames = 300, kRows = 5, kColumns = 6;
constexpr double kSpacing = 20.0;  // mm between neighbouring markers

/// Markers 20 mm apart on a face that turns and nods (rigid) and smiles (a smooth bump of
/// motion), at 60 Hz, in mm, with 0.02 mm of tracker noise.
MarkerSet smoothTake() {
    MarkerSet take;
    take.rateHz = 60;
    take.units = "mm";
    const int n = kRows * kColumns;
    for (int i = 0; i < n; ++i) take.labels.push_back("M" + std::to_string(i));
    take.positions.resize(kFrames, 3 * n);
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0.0, 0.02);
    for (int k = 0; k < kFrames; ++k) {
        const double t = k / 60.0;
        const Eigen::Matrix3d turn =
            (Eigen::AngleAxisd(0.3 * std::sin(1.1 * t), Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.1 * std::sin(0.7 * t + 1), Eigen::Vector3d::UnitX()))
                .toRotationMatrix();
        const Eigen::Vector3d shift(30 * std::sin(0.5 * t), 10 * std::cos(0.9 * t), 5 * std::sin(1.7 * t));
        const double smile = 0.5 - 0.5 * std::cos(2.0 * t);  // 0..1
        for (int r = 0; r < kRows; ++r)
            for (int c = 0; c < kColumns; ++c) {
                const Eigen::Vector3d rest(kSpacing * c, kSpacing * r, 0.0);
                const double bump = std::exp(-(rest - Eigen::Vector3d(50, 20, 0)).squaredNorm() / (2 * 30.0 * 30.0));
                const Eigen::Vector3d expressed = rest + smile * bump * Eigen::Vector3d(4.0, 6.0, 3.0);
                const Eigen::Vector3d at = turn * expressed + shift + Eigen::Vector3d(noise(random), noise(random), noise(random));
                take.positions.block<1, 3>(k, 3 * (r * kColumns + c)) = at.transpose();
            }
    }
    return take;
}

Eigen::RowVector3d sample(const MarkerSet& take, int frame, int marker) { return take.positions.block<1, 3>(frame, 3 * marker); }
void place(MarkerSet& take, int frame, int marker, const Eigen::RowVector3d& at) { take.positions.block<1, 3>(frame, 3 * marker) = at; }

/// Markers a and b's labels exchanged for `frames` frames from `first`.
void swapLabels(MarkerSet& take, int a, int b, int first, int frames) {
    for (int f = first; f < first + frames; ++f) {
        const Eigen::RowVector3d pa = sample(take, f, a);
        place(take, f, a, sample(take, f, b));
        place(take, f, b, pa);
    }
}

std::vector<std::pair<int, int>> spansOf(const std::vector<FrameSpan>& spans) {
    std::vector<std::pair<int, int>> out;
    for (const FrameSpan& s : spans) out.emplace_back(s.first, s.last);
    return out;
}

/// Every finding of the report, other than at `marker`, is empty.
void expectNothingElse(const CleaningReport& report, std::vector<int> markers) {
    for (int m = 0; m < static_cast<int>(report.markers.size()); ++m) {
        if (std::find(markers.begin(), markers.end(), m) != markers.end()) continue;
        EXPECT_TRUE(report.markers[m].rejected.empty()) << "marker " << m << " from frame " << report.markers[m].rejected[0].first;
        EXPECT_TRUE(report.markers[m].frozen.empty()) << "marker " << m;
    }
}

TEST(MarkerCleaning, ASmoothTakeIsLeftAsItIs) {
    MarkerSet take = smoothTake();
    const Eigen::MatrixXd before = take.positions;
    const CleaningReport report = cleanMarkers(take, {}, 1.0);
    EXPECT_EQ(report.rejectedSamples(), 0);
    EXPECT_EQ(report.frozenSamples(), 0);
    EXPECT_TRUE(report.swaps.empty());
    EXPECT_TRUE(report.jumps.empty());
    EXPECT_TRUE(take.positions == before);
    // The noise is 0.02 mm per axis: a 3D RMS of 0.035 mm, and motion adds a little.
    EXPECT_GT(report.maxJitterMm(), 0.03);
    EXPECT_LT(report.maxJitterMm(), 0.06);
    EXPECT_EQ(report.notice("take.csv"), "");
}

TEST(MarkerCleaning, SpikesOfOneToThreeFramesAreLeftOut) {
    MarkerSet take = smoothTake();
    const MarkerSet clean = take;
    const Eigen::RowVector3d up(0.6, -0.48, 0.64);  // unit length
    struct Spike {
        int marker, frame, width;
        double mm;
    };
    const std::vector<Spike> spikes = {{3, 40, 1, 3.0}, {10, 90, 1, 30.0}, {17, 140, 2, 4.0}, {22, 190, 3, 8.0}, {28, 250, 2, 60.0}};
    for (const Spike& s : spikes)
        for (int f = s.frame; f < s.frame + s.width; ++f) place(take, f, s.marker, sample(take, f, s.marker) + s.mm * up);
    const CleaningReport report = cleanMarkers(take, {}, 1.0);
    std::vector<int> faulty;
    for (const Spike& s : spikes) {
        faulty.push_back(s.marker);
        EXPECT_EQ(spansOf(report.markers[s.marker].rejected), (std::vector<std::pair<int, int>>{{s.frame, s.frame + s.width - 1}})) << s.mm << " mm";
        for (int f = s.frame; f < s.frame + s.width; ++f) EXPECT_TRUE(take.missing(f, s.marker));
    }
    expectNothingElse(report, faulty);
    EXPECT_TRUE(report.swaps.empty());
    // Everything else is as it was.
    for (int k = 0; k < kFrames; ++k)
        for (int m = 0; m < take.markerCount(); ++m)
            if (!take.missing(k, m)) EXPECT_EQ(sample(take, k, m), sample(clean, k, m));
}

TEST(MarkerCleaning, SwappedLabelsAreExchangedBack) {
    MarkerSet take = smoothTake();
    const MarkerSet clean = take;
    swapLabels(take, 7, 8, 30, 1);     // neighbours, one frame
    swapLabels(take, 13, 19, 80, 20);  // neighbours (one row apart)
    swapLabels(take, 0, 29, 150, 50);  // opposite corners
    swapLabels(take, 4, 5, 260, 40);   // to the end of the take
    const CleaningReport report = cleanMarkers(take, {}, 1.0);
    ASSERT_EQ(report.swaps.size(), 4u);
    const auto expectSwap = [&](const MarkerSwap& s, int a, int b, int first, int last) {
        EXPECT_EQ(std::minmax(s.a, s.b), std::minmax(a, b));
        EXPECT_EQ(s.frames.first, first);
        EXPECT_EQ(s.frames.last, last);
    };
    expectSwap(report.swaps[0], 7, 8, 30, 30);
    expectSwap(report.swaps[1], 13, 19, 80, 99);
    expectSwap(report.swaps[2], 0, 29, 150, 199);
    expectSwap(report.swaps[3], 4, 5, 260, 299);
    EXPECT_EQ(report.markers[0].swaps, 1);
    EXPECT_EQ(report.rejectedSamples(), 0);
    EXPECT_TRUE(take.positions == clean.positions);  // bit for bit
}

TEST(MarkerCleaning, AMarkerOnAnotherOrSlidingAwayIsLeftOutUntilItReturns) {
    MarkerSet take = smoothTake();
    // Marker 9's label on marker 10 for 24 frames (a ghost the tracker took for it).
    for (int f = 100; f < 124; ++f) place(take, f, 9, sample(take, f, 10));
    // Marker 20 slides 12 mm away over 20 frames and snaps back.
    const Eigen::RowVector3d away(0.0, 0.6, 0.8);
    for (int f = 200; f < 220; ++f) place(take, f, 20, sample(take, f, 20) + 12.0 * (f - 199) / 20.0 * away);
    const CleaningReport report = cleanMarkers(take, {}, 1.0);
    EXPECT_EQ(spansOf(report.markers[9].rejected), (std::vector<std::pair<int, int>>{{100, 123}}));
    // The slide is left out from where it is a quarter of the way (3 mm) off, to the snap.
    ASSERT_EQ(report.markers[20].rejected.size(), 1u);
    EXPECT_EQ(report.markers[20].rejected[0].last, 219);
    EXPECT_LE(report.markers[20].rejected[0].first, 205);
    EXPECT_GE(report.markers[20].rejected[0].first, 203);
    expectNothingElse(report, {9, 20});
}

TEST(MarkerCleaning, AJumpThatNeverReturnsIsReportedNotRepaired) {
    MarkerSet take = smoothTake();
    for (int f = 150; f < kFrames; ++f) place(take, f, 12, sample(take, f, 12) + Eigen::RowVector3d(0, 0, 15.0));
    const MarkerSet jumped = take;
    const CleaningReport report = cleanMarkers(take, {}, 1.0);
    ASSERT_EQ(report.jumps.size(), 1u);
    EXPECT_EQ(report.jumps[0].marker, 12);
    EXPECT_EQ(report.jumps[0].frame, 150);
    EXPECT_NEAR(report.jumps[0].mm, 15.0, 0.5);
    EXPECT_EQ(report.rejectedSamples(), 0);
    EXPECT_TRUE(take.positions == jumped.positions);
    EXPECT_NE(report.notice("t.csv").find("'M12' jumps 15 mm at frame 150 and does not return"), std::string::npos) << report.notice("t.csv");
}

TEST(MarkerCleaning, AFrozenMarkerIsFoundOnlyWhileItsNeighboursMove) {
    MarkerSet take = smoothTake();
    for (int f = 61; f <= 100; ++f) place(take, f, 14, sample(take, 60, 14));  // lost at frame 60
    const CleaningReport report = cleanMarkers(take, {}, 1.0);
    EXPECT_EQ(spansOf(report.markers[14].frozen), (std::vector<std::pair<int, int>>{{61, 100}}));
    EXPECT_FALSE(take.missing(60, 14));  // its last real sample
    expectNothingElse(report, {14});

    // A face that holds still is not frozen.
    MarkerSet still = smoothTake();
    for (int k = 1; k < kFrames; ++k) still.positions.row(k) = still.positions.row(0);
    EXPECT_EQ(cleanMarkers(still, {}, 1.0).frozenSamples(), 0);
}

TEST(MarkerCleaning, SkinThatKeepsStillAndGoesOnFromThereIsNotFrozen) {
    // A synthetic take (facecap_dev's): no noise, and skin that no expression moves keeps
    // exactly still while its neighbours move, then moves on from where it was.
    MarkerSet take = smoothTake();
    const Eigen::RowVector3d held = sample(take, 60, 14);
    for (int f = 61; f <= 100; ++f) {
        const Eigen::RowVector3d offset = sample(take, 101, 14) - held;  // the track after it, moved back to meet it
        place(take, f, 14, held);
        if (f == 100)
            for (int g = 101; g < kFrames; ++g) place(take, g, 14, sample(take, g, 14) - offset);
    }
    const CleaningReport report = cleanMarkers(take, {}, 1.0);
    EXPECT_TRUE(report.markers[14].frozen.empty()) << spansOf(report.markers[14].frozen).size();
}

TEST(MarkerCleaning, RealTakesWithoutFaultsLoseNothing) {
    // AnimFace's real 60 Hz capture (cm) and facecap_dev's 30 Hz performance (cm, no noise,
    // fast ARKit expressions): their markers are where they were.
    for (const char* file : {"/animface_eyebrows/Eyebrows.csv", "/facecap_dev/markers.csv"}) {
        auto take = readMocap(std::string(FACEDRIVE_SHARED_DATA) + file);
        if (!take) GTEST_SKIP() << "no shared data: " << take.error().message;
        const CleaningReport report = cleanMarkers(*take, {}, 10.0);
        EXPECT_EQ(report.rejectedSamples() + report.frozenSamples(), 0) << file << ": " << report.summary();
        EXPECT_TRUE(report.swaps.empty()) << file;
    }
}

TEST(MarkerCleaning, ASlowerTakeHasLargerStepsBetweenFramesAndThresholdsToMatch) {
    const CleaningOptions at30 = forFrameRate({}, 30), at120 = forFrameRate({}, 120), unknown = forFrameRate({}, 0);
    EXPECT_EQ(at30.jumpMm, 2 * CleaningOptions{}.jumpMm);
    EXPECT_EQ(at30.spikeMm, 2 * CleaningOptions{}.spikeMm);
    EXPECT_EQ(at120.jumpMm, CleaningOptions{}.jumpMm);
    EXPECT_EQ(unknown.spikeMm, CleaningOptions{}.spikeMm);
    // Every second frame of the smooth take, and a 7 mm step: over 60 Hz's 5 mm, under 30 Hz's 10.
    MarkerSet take = smoothTake(), slow = take;
    slow.rateHz = 30;
    slow.positions.resize(kFrames / 2, take.positions.cols());
    for (int k = 0; k < kFrames / 2; ++k) slow.positions.row(k) = take.positions.row(2 * k);
    for (int k = 75; k < kFrames / 2; ++k) place(slow, k, 14, sample(slow, k, 14) + Eigen::RowVector3d(0, 0, 7));
    EXPECT_TRUE(cleanMarkers(slow, {}, 1.0).jumps.empty());
}

TEST(MarkerCleaning, JitterIsMeasuredAndAJitteringMarkerSmoothed) {
    MarkerSet take = smoothTake();
    const MarkerSet clean = take;
    std::mt19937 random(3);
    std::normal_distribution<double> noise(0.0, 1.0);  // 1 mm per axis: 1.73 mm RMS in 3D
    for (int k = 0; k < kFrames; ++k) place(take, k, 16, sample(take, k, 16) + Eigen::RowVector3d(noise(random), noise(random), noise(random)));
    const Eigen::MatrixXd noisy = take.positions;
    CleaningOptions report;
    report.mode = CleaningMode::Report;
    const CleaningReport found = cleanMarkers(take, report, 1.0);
    EXPECT_NEAR(found.markers[16].jitterMm, std::sqrt(3.0), 0.25);
    EXPECT_TRUE(take.positions == noisy);  // report only
    const CleaningReport repaired = cleanMarkers(take, {}, 1.0);
    EXPECT_EQ(repaired.markers[16].smoothing, 3);
    EXPECT_EQ(repaired.markers[15].smoothing, 0);
    const auto rms = [&](const Eigen::MatrixXd& p) {
        double sum = 0;
        int count = 0;
        for (int k = 0; k < kFrames; ++k)
            if (!std::isnan(p(k, 48))) sum += (p.block<1, 3>(k, 48) - clean.positions.block<1, 3>(k, 48)).squaredNorm(), ++count;
        return std::sqrt(sum / count);
    };
    EXPECT_LT(rms(take.positions), 0.5 * rms(noisy));
}

TEST(MarkerCleaning, MissingSamplesAreDataAndUnitsScaleTheThresholds) {
    MarkerSet take = smoothTake();
    for (int f = 50; f < 80; ++f) take.positions.block<1, 3>(f, 3 * 6).setConstant(kMissing);          // a long gap
    for (int f = 0; f < kFrames; f += 7) take.positions.block<1, 3>(f, 3 * 11).setConstant(kMissing);  // a flickering marker
    MarkerSet inCm = take;
    inCm.positions /= 10.0;
    place(take, 150, 2, sample(take, 150, 2) + Eigen::RowVector3d(0, 0, 10.0));
    place(inCm, 150, 2, sample(inCm, 150, 2) + Eigen::RowVector3d(0, 0, 1.0));
    for (auto [set, mmPerUnit] : {std::pair{&take, 1.0}, std::pair{&inCm, 10.0}}) {
        const CleaningReport report = cleanMarkers(*set, {}, mmPerUnit);
        EXPECT_EQ(spansOf(report.markers[2].rejected), (std::vector<std::pair<int, int>>{{150, 150}}));
        expectNothingElse(report, {2});
        EXPECT_TRUE(report.jumps.empty());
    }
}

TEST(MarkerCleaning, OptionsAreChecked) {
    CleaningOptions o;
    o.spikeMm = 0;
    EXPECT_EQ(checkCleaningOptions(o).error().option, "spikeMm");
    o = {};
    o.jumpMm = INFINITY;
    EXPECT_EQ(checkCleaningOptions(o).error().option, "jumpMm");
    o = {};
    o.frozenFrames = 1;
    EXPECT_EQ(checkCleaningOptions(o).error().option, "clean");
    EXPECT_TRUE(checkCleaningOptions({}).ok());
    EXPECT_EQ(parseCleaningMode("report"), CleaningMode::Report);
    EXPECT_FALSE(parseCleaningMode("fix"));
}

/// The take's frames through a live cleaner: rows as a live stream carries them.
MarkerSet cleanedLive(const MarkerSet& take, LiveCleaningCounts* counts = nullptr, double mmPerUnit = 1.0) {
    MarkerSet out = take;
    LiveMarkerCleaner cleaner(take.markerCount(), forFrameRate({}, take.rateHz), mmPerUnit);
    Eigen::MatrixX3d frame(take.markerCount(), 3);
    for (int k = 0; k < take.frameCount(); ++k) {
        for (int m = 0; m < take.markerCount(); ++m) frame.row(m) = sample(take, k, m);
        cleaner.apply(frame, k);
        for (int m = 0; m < take.markerCount(); ++m) place(out, k, m, frame.row(m));
    }
    if (counts) *counts = cleaner.counts();
    return out;
}

/// facecap_dev's recorded performance as a noiseless capture (cm): the true skin
/// (truth.pc2, 30 Hz) at the rig's 60 features and at 12 points of the mouth's edge (the
/// inner lips, which the recording opens by up to 24 mm in a frame), resampled to `rateHz`
/// at `speed` times the recorded pace (Catmull-Rom between its frames); with the markers'
/// distances along the skin. nullopt without the shared data.
struct SkinTake {
    MarkerSet take;
    Eigen::MatrixXd skin;
};
std::optional<SkinTake> fastSpeech(double rateHz, double speed) {
    const std::string dir = std::string(FACEDRIVE_SHARED_DATA) + "/facecap_dev/";
    auto rig = readRigFile(dir + "rig.json");
    auto mesh = loadMesh(dir + "face.obj");
    auto truth = readPointCache(dir + "truth.pc2");
    if (!rig || !mesh || !truth) return std::nullopt;
    SkinTake out;
    MarkerSet& take = out.take;
    std::vector<int> vertices;
    for (const FeaturePoint& f : rig->features) take.labels.push_back(f.name), vertices.push_back(f.vertex);
    auto loops = boundaryLoops(*mesh);  // the neck's is the longest, the mouth's next
    std::sort(loops.begin(), loops.end(), [](const BoundaryLoop& a, const BoundaryLoop& b) { return a.length > b.length; });
    const std::vector<int>& mouth = loops.at(1).vertices;
    for (size_t i = 0; i < mouth.size(); i += mouth.size() / 12) take.labels.push_back("LIP" + std::to_string(i)), vertices.push_back(mouth[i]);
    const int n = static_cast<int>(vertices.size()), recorded = static_cast<int>(truth->samples.size());
    const auto at = [&](int k, int m) {
        const std::vector<float>& s = truth->samples[std::clamp(k, 0, recorded - 1)];
        return Eigen::RowVector3d(s[3 * vertices[m]], s[3 * vertices[m] + 1], s[3 * vertices[m] + 2]);
    };
    const int frames = static_cast<int>((recorded - 1) / 30.0 / speed * rateHz) + 1;
    take.rateHz = rateHz;
    take.units = "cm";
    take.positions.resize(frames, 3 * n);
    for (int k = 0; k < frames; ++k) {
        const double t = k / rateHz * speed * 30.0;
        const int i = std::min(static_cast<int>(t), recorded - 2);
        const double u = t - i;
        for (int m = 0; m < n; ++m) {
            const Eigen::RowVector3d p0 = at(i - 1, m), p1 = at(i, m), p2 = at(i + 1, m), p3 = at(i + 2, m);
            take.positions.block<1, 3>(k, 3 * m) =
                0.5 * (2 * p1 + (p2 - p0) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u + (3 * p1 - p0 - 3 * p2 + p3) * u * u * u);
        }
    }
    auto geodesics = computeGeodesics(*mesh, vertices, {});
    if (!geodesics) return std::nullopt;
    out.skin.resize(n, n);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) out.skin(a, b) = (*geodesics)(vertices[a], b);
    return out;
}

TEST(MarkerCleaning, FastSpeechIsNoFaultAtAnyRate) {
    // The lips move up to 31 mm between frames at 24 Hz, 7 mm at 120 Hz, and the other lip,
    // a few mm away, the other way: a clean take, whatever its rate, whole or live. (Live at
    // 60 Hz and twice the pace, the jaw shutting from rest by 12 mm in a frame is taken for
    // a jump: docs/CLEANING.md.)
    for (auto [rateHz, speed] : {std::pair{24.0, 1.0}, {30.0, 1.0}, {60.0, 1.0}, {120.0, 1.0}, {30.0, 1.5}, {30.0, 2.0}, {60.0, 2.0}, {120.0, 2.0}}) {
        auto speech = fastSpeech(rateHz, speed);
        if (!speech) GTEST_SKIP() << "no shared data";
        const std::string name = std::to_string(int(rateHz)) + " Hz at " + std::to_string(speed) + " times the pace";
        for (const Eigen::MatrixXd* skin : std::vector<const Eigen::MatrixXd*>{nullptr, &speech->skin}) {
            MarkerSet take = speech->take;
            const CleaningReport report = cleanMarkers(take, {}, 10.0, skin);
            EXPECT_EQ(report.rejectedSamples() + report.frozenSamples(), 0) << name << (skin ? ", along the skin: " : ": ") << report.summary();
            EXPECT_TRUE(report.swaps.empty() && report.jumps.empty()) << name;
        }
        if (speed > 1.5 && rateHz < 120) continue;
        LiveMarkerCleaner live(speech->take.markerCount(), forFrameRate({}, rateHz), 10.0, nullptr, speech->skin);
        Eigen::MatrixX3d frame(speech->take.markerCount(), 3);
        for (int k = 0; k < speech->take.frameCount(); ++k) {
            for (int m = 0; m < speech->take.markerCount(); ++m) frame.row(m) = sample(speech->take, k, m);
            live.apply(frame, k);
        }
        const LiveCleaningCounts counts = live.counts();
        EXPECT_EQ(counts.rejectedSamples + counts.frozenSamples + counts.swaps + counts.unresolvedJumps, 0)
            << name << " live: " << counts.rejectedSamples << " rejected, " << counts.frozenSamples << " frozen, " << counts.swaps << " swaps, "
            << counts.unresolvedJumps << " unresolved jumps";
    }
}

TEST(LiveMarkerCleaning, AgreesWithTheWholeTakeWhereNoLookAheadIsNeeded) {
    MarkerSet take = smoothTake();
    swapLabels(take, 7, 8, 30, 1);
    swapLabels(take, 0, 29, 150, 50);
    place(take, 60, 3, sample(take, 60, 3) + Eigen::RowVector3d(0, 30, 0));  // spikes over the jump threshold
    for (int f = 90; f < 92; ++f) place(take, f, 17, sample(take, f, 17) + Eigen::RowVector3d(12, 0, 0));
    for (int f = 100; f < 124; ++f) place(take, f, 9, sample(take, f, 10));  // a ghost on a neighbour
    LiveCleaningCounts counts;
    const MarkerSet live = cleanedLive(take, &counts);
    MarkerSet offline = take;
    const CleaningReport report = cleanMarkers(offline, {}, 1.0);
    ASSERT_EQ(report.swaps.size(), 2u);
    EXPECT_EQ(counts.swaps, 4);  // each swap and its swap back
    EXPECT_EQ(counts.rejectedSamples, report.rejectedSamples());
    EXPECT_EQ(counts.rejectedSamples, 1 + 2 + 24);
    EXPECT_EQ(counts.unresolvedJumps, 0);
    for (int k = 0; k < kFrames; ++k)
        for (int m = 0; m < take.markerCount(); ++m) {
            ASSERT_EQ(live.missing(k, m), offline.missing(k, m)) << "frame " << k << " marker " << m;
            if (!live.missing(k, m)) ASSERT_EQ(sample(live, k, m), sample(offline, k, m)) << "frame " << k << " marker " << m;
        }
}

TEST(LiveMarkerCleaning, RealTakesWithoutFaultsLoseNothing) {
    // AnimFace's real capture, and facecap_dev's noiseless synthetic skin, which keeps
    // exactly still at times while its neighbours go and come back (less than
    // liveFrozenMoveMm: without look-ahead the live cleaner cannot see them return).
    for (const char* file : {"/animface_eyebrows/Eyebrows.csv", "/facecap_dev/markers.csv"}) {
        auto take = readMocap(std::string(FACEDRIVE_SHARED_DATA) + file);
        if (!take) GTEST_SKIP() << "no shared data: " << take.error().message;
        LiveCleaningCounts counts;
        cleanedLive(*take, &counts, 10.0);
        EXPECT_EQ(counts.rejectedSamples, 0) << file;
        EXPECT_EQ(counts.swaps, 0) << file;
        EXPECT_EQ(counts.frozenSamples, 0) << file;
    }
}

TEST(LiveMarkerCleaning, FindsAFrozenMarkerOnceItHasStayedPutForFrozenFrames) {
    MarkerSet take = smoothTake();
    for (int f = 61; f <= 100; ++f) place(take, f, 14, sample(take, 60, 14));
    LiveCleaningCounts counts;
    const MarkerSet live = cleanedLive(take, &counts);
    const int frozenFrames = CleaningOptions{}.frozenFrames;
    for (int f = 61; f < 60 + frozenFrames; ++f) EXPECT_FALSE(live.missing(f, 14)) << f;  // it cannot know yet
    for (int f = 60 + frozenFrames; f <= 100; ++f) EXPECT_TRUE(live.missing(f, 14)) << f;
    EXPECT_FALSE(live.missing(101, 14));
    EXPECT_EQ(counts.frozenSamples, 100 - (60 + frozenFrames) + 1);
    EXPECT_EQ(counts.rejectedSamples, 0);
}

TEST(LiveMarkerCleaning, TakesASlidMarkerBackAfterItSettles) {
    // A slide cannot be seen coming live: the snap back is a jump from the slid track, and
    // the marker is believed again once it has been consistent for a few frames.
    MarkerSet take = smoothTake();
    for (int f = 200; f < 220; ++f) place(take, f, 20, sample(take, f, 20) + 12.0 * (f - 199) / 20.0 * Eigen::RowVector3d(0, 0.6, 0.8));
    LiveCleaningCounts counts;
    const MarkerSet live = cleanedLive(take, &counts);
    EXPECT_EQ(counts.rejectedSamples, 3);
    EXPECT_EQ(counts.unresolvedJumps, 1);
    for (int f = 220; f <= 222; ++f) EXPECT_TRUE(live.missing(f, 20)) << f;
    EXPECT_FALSE(live.missing(223, 20));
}

TEST(LiveMarkerCleaning, FrameNumbersFromTheNetworkAreAnyInt32) {
    // Numbers wrap, leap and repeat: the cleaner compares them without overflowing, and a
    // smooth face stays untouched.
    const MarkerSet take = smoothTake();
    LiveMarkerCleaner cleaner(take.markerCount(), {}, 1.0);
    Eigen::MatrixX3d frame(take.markerCount(), 3);
    const std::vector<int32_t> numbers = {INT32_MAX - 2, INT32_MAX - 1, INT32_MAX, INT32_MIN, INT32_MIN + 1, 0, 0, -5, INT32_MAX};
    for (size_t k = 0; k < numbers.size(); ++k) {
        for (int m = 0; m < take.markerCount(); ++m) frame.row(m) = sample(take, static_cast<int>(k), m);
        cleaner.apply(frame, numbers[k]);
        EXPECT_FALSE(frame.hasNaN()) << "frame " << k;
    }
    EXPECT_EQ(cleaner.counts().rejectedSamples, 0);
}

}  // namespace
}  // namespace fd
