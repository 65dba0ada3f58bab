#include <facedrive/capture/landmark_lifting.h>

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace fd {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMinimumPoints = 6;

/// Points that move little with the expression: the nose and the eyes' corners. The pose is
/// fitted on these alone, so a smile does not turn the head.
bool isRigidLandmark(const std::string& name) {
    return name.rfind("nose_", 0) == 0 || name == "right_eye_0" || name == "right_eye_3" || name == "left_eye_0" || name == "left_eye_3";
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d s;
    s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return s;
}

struct Pose {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

/// One frame's fit: the landmarks used, the model (the rig's rest landmarks plus the
/// neutral frame's offsets, and the basis's rows) and the camera.
class FrameFitter {
public:
    FrameFitter(const RigRuntime& rig, const PinholeCamera& camera, const std::vector<int>& features, std::vector<bool> rigid,
                const BlendshapeSolveOptions& solve)
        : m_camera(camera), m_rigid(std::move(rigid)), m_solve(solve) {
        const int m = static_cast<int>(features.size());
        m_rest.resize(m, 3);
        const int K = rig.blendshapes.shapeCount();
        m_deltas.resize(3 * m, K);
        for (int j = 0; j < m; ++j) {
            m_rest.row(j) = rig.featureRest.row(features[j]);
            if (K > 0) m_deltas.middleRows(3 * j, 3) = rig.blendshapes.featureDeltas.middleRows(3 * features[j], 3);
        }
        m_projected.names = rig.blendshapes.names;
        m_solve.strength = 1.0;
    }

    int shapeCount() const { return static_cast<int>(m_deltas.cols()); }
    void setOffsets(const Eigen::MatrixX3d& offsets) { m_rest += offsets, m_offsets = offsets; }
    Eigen::RowVector3d offset(int j) const { return m_offsets.row(j); }
    Eigen::Vector3d model(int j, const Eigen::VectorXd& w) const {
        Eigen::Vector3d p = m_rest.row(j).transpose();
        if (w.size() > 0) p.noalias() += m_deltas.middleRows(3 * j, 3) * w;
        return p;
    }
    /// The head-frame point seen at `pixel` at the depth of model point j (posed, weights `w`).
    Eigen::Vector3d seenAtModelDepth(const Eigen::Vector2d& pixel, int j, const Pose& pose, const Eigen::VectorXd& w) const {
        const double depth = (pose.R * model(j, w) + pose.t).z();
        return pose.R.transpose() * (m_camera.backProject(pixel, depth) - pose.t);
    }

    /// A frontal guess: the model's spread against the points' gives the depth.
    Pose initialPose(const Eigen::MatrixX2d& obs) const {
        Eigen::Vector3d cm = Eigen::Vector3d::Zero();
        Eigen::Vector2d cu = Eigen::Vector2d::Zero();
        int n = 0;
        for (int j = 0; j < obs.rows(); ++j)
            if (!std::isnan(obs(j, 0))) cm += m_rest.row(j).transpose(), cu += obs.row(j).transpose(), ++n;
        cm /= n, cu /= n;
        double sm = 0, su = 0;
        for (int j = 0; j < obs.rows(); ++j)
            if (!std::isnan(obs(j, 0))) sm += (m_rest.row(j).head<2>().transpose() - cm.head<2>()).norm(), su += (obs.row(j).transpose() - cu).norm();
        Pose pose;
        const double depth = su > 0 ? m_camera.focal * sm / su : 1.0;
        pose.t = m_camera.backProject(cu, -depth) - cm;
        return pose;
    }

    /// RMS pixels over the present points (rigid ones only when `rigidOnly`).
    double error(const Eigen::MatrixX2d& obs, const Pose& pose, const Eigen::VectorXd& w, bool rigidOnly) const {
        double sum = 0;
        int n = 0;
        for (int j = 0; j < obs.rows(); ++j) {
            if (std::isnan(obs(j, 0)) || (rigidOnly && !m_rigid[j])) continue;
            const Eigen::Vector3d X = pose.R * model(j, w) + pose.t;
            if (X.z() >= 0) return std::numeric_limits<double>::infinity();
            sum += (m_camera.project(X) - obs.row(j).transpose()).squaredNorm(), ++n;
        }
        return n > 0 ? std::sqrt(sum / n) : kNaN;
    }

    /// Levenberg-Marquardt on the six pose parameters (rotation increments on the left), on
    /// the rigid points alone or on every point.
    void fitPose(const Eigen::MatrixX2d& obs, const Eigen::VectorXd& w, bool rigidOnly, Pose& pose) const {
        double lambda = 1e-3, current = error(obs, pose, w, rigidOnly);
        for (int it = 0; it < 30; ++it) {
            Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
            Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
            for (int j = 0; j < obs.rows(); ++j) {
                if (std::isnan(obs(j, 0)) || (rigidOnly && !m_rigid[j])) continue;
                const Eigen::Vector3d RP = pose.R * model(j, w), X = RP + pose.t;
                const Eigen::Matrix<double, 2, 3> Jc = m_camera.jacobian(X);
                Eigen::Matrix<double, 2, 6> J;
                J.leftCols<3>() = Jc * -skew(RP);
                J.rightCols<3>() = Jc;
                const Eigen::Vector2d r = m_camera.project(X) - obs.row(j).transpose();
                H.noalias() += J.transpose() * J;
                g.noalias() += J.transpose() * r;
            }
            bool stepped = false;
            for (int tries = 0; tries < 8 && !stepped; ++tries) {
                Eigen::Matrix<double, 6, 6> A = H;
                A.diagonal() += lambda * (H.diagonal().array() + 1e-12).matrix();
                const Eigen::Matrix<double, 6, 1> d = -A.ldlt().solve(g);
                Pose next = pose;
                const double angle = d.head<3>().norm();
                if (angle > 0) next.R = Eigen::AngleAxisd(angle, d.head<3>() / angle).toRotationMatrix() * pose.R;
                next.t += d.tail<3>();
                const double e = error(obs, next, w, rigidOnly);
                if (e < current) {
                    const bool converged = current - e < 1e-9 * (1 + current);
                    pose = next, current = e, lambda = std::max(lambda * 0.1, 1e-9), stepped = true;
                    if (converged) return;
                } else {
                    lambda *= 10;
                }
            }
            if (!stepped) return;
        }
    }

    /// The weights' bounded, regularised solve on the projection linearised at `w`.
    Result<void> fitWeights(const Eigen::MatrixX2d& obs, const Pose& pose, Eigen::VectorXd& w) {
        const int K = shapeCount(), m = static_cast<int>(obs.rows());
        m_projected.featureDeltas.setZero(3 * m, K);
        Eigen::MatrixX3d target = Eigen::MatrixX3d::Constant(m, 3, kNaN);
        for (int j = 0; j < m; ++j) {
            if (std::isnan(obs(j, 0))) continue;
            const Eigen::Vector3d X = pose.R * model(j, w) + pose.t;
            const Eigen::MatrixXd Jw = m_camera.jacobian(X) * pose.R * m_deltas.middleRows(3 * j, 3);  // 2 x K
            m_projected.featureDeltas.middleRows(3 * j, 2) = Jw;
            target.row(j).head<2>() = (obs.row(j).transpose() - m_camera.project(X) + Jw * w).transpose();
            target(j, 2) = 0.0;
        }
        m_projected.finish();
        const Eigen::VectorXd start = w;
        return solveBlendshapeWeights(m_projected, target, m_solve, start, w, m_scratch);
    }

private:
    PinholeCamera m_camera;
    std::vector<bool> m_rigid;
    BlendshapeSolveOptions m_solve;
    Eigen::MatrixX3d m_rest, m_offsets;
    Eigen::MatrixXd m_deltas;
    BlendshapeBasis m_projected;  // the basis as the camera sees it, at the current pose and weights
    BlendshapeScratch m_scratch;
};

}  // namespace

std::optional<ContourLandmarks> parseContourLandmarks(const std::string& name) {
    if (name == "exclude") return ContourLandmarks::Exclude;
    if (name == "fixed") return ContourLandmarks::Fixed;
    return std::nullopt;
}

Result<LiftedTake> liftLandmarks(const RigRuntime& rig, const LandmarkTrack& track, const LiftOptions& options, const std::string& trackName) {
    LiftedTake lifted;
    lifted.fovDegrees = options.fovDegrees > 0 ? options.fovDegrees : track.fovDegrees > 0 ? track.fovDegrees : kDefaultWebcamFovDegrees;
    if (!(lifted.fovDegrees > 1.0 && lifted.fovDegrees < 170.0))
        return makeOptionError(ErrorCode::InvalidInput, "fovDegrees",
                               "a field of view of " + std::to_string(lifted.fovDegrees) + " degrees is out of range (1 to 170)");
    if (track.width <= 0 || track.height <= 0) return makeError(ErrorCode::InvalidInput, trackName + ": the landmarks' image size is unknown");
    const PinholeCamera camera = PinholeCamera::fromFov(lifted.fovDegrees, track.width, track.height);
    // The track's points that are features of the rig.
    std::vector<int> points, features;
    std::vector<bool> rigid;
    std::vector<std::string> excluded;  // contour features of the rig: columns that stay missing
    int rigidCount = 0;
    for (int p = 0; p < track.pointCount(); ++p) {
        const std::string& label = track.labels[static_cast<size_t>(p)];
        const int f = rig.featureIndex(label);
        if (f < 0) continue;
        if (options.contour == ContourLandmarks::Exclude && label.rfind("jaw_", 0) == 0) {
            excluded.push_back(label);
            continue;
        }
        points.push_back(p), features.push_back(f), rigid.push_back(isRigidLandmark(label));
        rigidCount += rigid.back() ? 1 : 0;
        lifted.markers.labels.push_back(label);
    }
    const int m = static_cast<int>(points.size());
    if (m < kMinimumPoints || rigidCount < 4)
        return makeError(ErrorCode::InvalidInput, trackName + ": only " + std::to_string(m) + " of its " + std::to_string(track.pointCount()) +
                                                      " points are features of the rig; a rig made from a video has them (facedrive rig --video)");
    FrameFitter fitter(rig, camera, features, rigid, options.solve);
    const int K = fitter.shapeCount();
    const int frames = track.frameCount();
    const auto observed = [&](int k) {
        Eigen::MatrixX2d obs(m, 2);
        for (int j = 0; j < m; ++j) obs.row(j) << track.points(k, 2 * points[j]), track.points(k, 2 * points[j] + 1);
        return obs;
    };
    const auto hasFace = [&](const Eigen::MatrixX2d& obs) {
        int present = 0, presentRigid = 0;
        for (int j = 0; j < m; ++j)
            if (!std::isnan(obs(j, 0))) ++present, presentRigid += rigid[j] ? 1 : 0;
        return present >= kMinimumPoints && presentRigid >= 4;
    };

    // The neutral frame: its pose with no expression, and each point's offset from the rig's
    // landmark in the image plane (who the person is, and the tracker's own bias), kept in
    // the model so the neutral frame lifts to itself and later frames move from it.
    int neutral = options.neutralFrame;
    if (neutral < 0) {
        for (int k = 0; k < frames && neutral < 0; ++k)
            if (hasFace(observed(k))) neutral = k;
        if (neutral < 0) return makeError(ErrorCode::InvalidInput, trackName + ": no frame has a face");
    } else if (neutral >= frames) {
        return makeOptionError(ErrorCode::InvalidInput, "neutralFrame",
                               "frame " + std::to_string(neutral) + " is past the last of " + trackName + " (" + std::to_string(frames) + " frames)");
    } else if (!hasFace(observed(neutral))) {
        return makeOptionError(ErrorCode::InvalidInput, "neutralFrame", "frame " + std::to_string(neutral) + " of " + trackName + " has no face");
    }
    lifted.neutralFrame = neutral;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(K);
    const Eigen::MatrixX2d neutralObs = observed(neutral);
    Pose neutralPose = fitter.initialPose(neutralObs);
    fitter.fitPose(neutralObs, zero, false, neutralPose);  // every point: the neutral face has no expression to take up
    {
        Eigen::MatrixX3d offsets = Eigen::MatrixX3d::Zero(m, 3);
        for (int j = 0; j < m; ++j)
            if (!std::isnan(neutralObs(j, 0)))
                offsets.row(j) = (fitter.seenAtModelDepth(neutralObs.row(j).transpose(), j, neutralPose, zero) - fitter.model(j, zero)).transpose();
        fitter.setOffsets(offsets);
    }

    lifted.markers.labels.insert(lifted.markers.labels.end(), excluded.begin(), excluded.end());
    lifted.markers.positions = Eigen::MatrixXd::Constant(frames, 3 * lifted.markers.markerCount(), kNaN);
    lifted.markers.rateHz = track.rateHz;
    lifted.weights = Eigen::MatrixXd::Zero(frames, K);
    lifted.reprojectionPx.assign(static_cast<size_t>(frames), kNaN);
    Eigen::Isometry3d none = Eigen::Isometry3d::Identity();
    none.translation().setConstant(kNaN);
    lifted.poses.assign(static_cast<size_t>(frames), none);
    Pose previous = neutralPose;
    Eigen::VectorXd w = zero;
    bool previousHadFace = true;
    for (int k = 0; k < frames; ++k) {
        const Eigen::MatrixX2d obs = observed(k);
        if (!hasFace(obs)) {
            ++lifted.framesWithoutFace, previousHadFace = false;
            continue;
        }
        // From the previous frame's pose; after a frame without a face (a cut, the face
        // back in view) also from a fresh guess, keeping the better.
        std::vector<Pose> starts{previous};
        if (!previousHadFace) starts.push_back(fitter.initialPose(obs));
        Pose best;
        Eigen::VectorXd bestW = w;
        double bestError = std::numeric_limits<double>::infinity();
        for (Pose pose : starts) {
            Eigen::VectorXd wk = previousHadFace ? w : zero;
            for (int it = 0; it < std::max(1, options.iterations); ++it) {
                fitter.fitPose(obs, wk, true, pose);  // the rigid points: on all, the pose takes up some of the expression (docs/VIDEO.md)
                if (K == 0) break;
                if (auto solved = fitter.fitWeights(obs, pose, wk); !solved) return prefixed(solved.error(), trackName + ": frame " + std::to_string(k) + ": ");
            }
            if (K > 0) fitter.fitPose(obs, wk, true, pose);
            const double e = fitter.error(obs, pose, wk, false);
            if (e < bestError) bestError = e, best = pose, bestW = wk;
        }
        previous = best, w = bestW, previousHadFace = true;
        lifted.reprojectionPx[static_cast<size_t>(k)] = bestError;
        lifted.weights.row(k) = w.transpose();
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = best.R, pose.translation() = best.t;
        lifted.poses[static_cast<size_t>(k)] = pose;
        for (int j = 0; j < m; ++j)  // the rig's landmark moved as the face moved
            if (!std::isnan(obs(j, 0)))
                lifted.markers.positions.block<1, 3>(k, 3 * j) = fitter.seenAtModelDepth(obs.row(j).transpose(), j, best, w).transpose() - fitter.offset(j);
    }
    return lifted;
}

}  // namespace fd
