#include <facedrive/capture/landmark_lifting.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>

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

/// A lifter's state: FrameFitter is internal to this file.
struct LandmarkLifter::State {
    std::vector<int> points;  // the track's point of each lifted feature
    std::vector<bool> rigid;
    std::optional<FrameFitter> fitter;
    Pose previous;
    Eigen::VectorXd w;
    bool hasNeutral = false, previousHadFace = true;
    int iterations = 4;
};

LandmarkLifter::LandmarkLifter() : m_state(std::make_unique<State>()) {}
LandmarkLifter::LandmarkLifter(LandmarkLifter&&) noexcept = default;
LandmarkLifter& LandmarkLifter::operator=(LandmarkLifter&&) noexcept = default;
LandmarkLifter::~LandmarkLifter() = default;

Result<LandmarkLifter> LandmarkLifter::create(const RigRuntime& rig, const std::vector<std::string>& pointLabels, int width, int height, double trackFov,
                                              const LiftOptions& options, const std::string& trackName) {
    LandmarkLifter lifter;
    lifter.m_fov = options.fovDegrees > 0 ? options.fovDegrees : trackFov > 0 ? trackFov : kDefaultWebcamFovDegrees;
    if (!(lifter.m_fov > 1.0 && lifter.m_fov < 170.0))
        return makeOptionError(ErrorCode::InvalidInput, "fovDegrees",
                               "a field of view of " + std::to_string(lifter.m_fov) + " degrees is out of range (1 to 170)");
    if (width <= 0 || height <= 0) return makeError(ErrorCode::InvalidInput, trackName + ": the landmarks' image size is unknown");
    State& state = *lifter.m_state;
    std::vector<int> features;
    std::vector<std::string> excluded;  // contour features of the rig: columns that stay missing
    int rigidCount = 0;
    for (int p = 0; p < static_cast<int>(pointLabels.size()); ++p) {
        const std::string& label = pointLabels[static_cast<size_t>(p)];
        const int f = rig.featureIndex(label);
        if (f < 0) continue;
        if (options.contour == ContourLandmarks::Exclude && label.rfind("jaw_", 0) == 0) {
            excluded.push_back(label);
            continue;
        }
        state.points.push_back(p), features.push_back(f), state.rigid.push_back(isRigidLandmark(label));
        rigidCount += state.rigid.back() ? 1 : 0;
        lifter.m_labels.push_back(label);
    }
    const int m = static_cast<int>(state.points.size());
    if (m < kMinimumPoints || rigidCount < 4)
        return makeError(ErrorCode::InvalidInput, trackName + ": only " + std::to_string(m) + " of its " + std::to_string(pointLabels.size()) +
                                                      " points are features of the rig; a rig made from a video has them (facedrive rig --video)");
    lifter.m_lifted = m;
    lifter.m_labels.insert(lifter.m_labels.end(), excluded.begin(), excluded.end());
    state.fitter.emplace(rig, PinholeCamera::fromFov(lifter.m_fov, width, height), features, state.rigid, options.solve);
    state.w = Eigen::VectorXd::Zero(state.fitter->shapeCount());
    state.iterations = std::max(1, options.iterations);
    return lifter;
}

int LandmarkLifter::shapeCount() const { return m_state->fitter->shapeCount(); }
bool LandmarkLifter::hasNeutral() const { return m_state->hasNeutral; }

Eigen::MatrixX2d LandmarkLifter::observed(const Eigen::Ref<const Eigen::RowVectorXd>& points) const {
    Eigen::MatrixX2d obs(m_lifted, 2);
    for (int j = 0; j < m_lifted; ++j) obs.row(j) << points(2 * m_state->points[j]), points(2 * m_state->points[j] + 1);
    return obs;
}

bool LandmarkLifter::hasFace(const Eigen::Ref<const Eigen::RowVectorXd>& points) const {
    int present = 0, presentRigid = 0;
    for (int j = 0; j < m_lifted; ++j)
        if (!std::isnan(points(2 * m_state->points[j]))) ++present, presentRigid += m_state->rigid[j] ? 1 : 0;
    return present >= kMinimumPoints && presentRigid >= 4;
}

void LandmarkLifter::setNeutral(const Eigen::Ref<const Eigen::RowVectorXd>& points) {
    // Its pose with no expression, and each point's offset from the rig's landmark in the
    // image plane (who the person is, and the tracker's own bias), kept in the model so the
    // neutral frame lifts to itself and later frames move from it.
    State& state = *m_state;
    FrameFitter& fitter = *state.fitter;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(fitter.shapeCount());
    const Eigen::MatrixX2d obs = observed(points);
    Pose pose = fitter.initialPose(obs);
    fitter.fitPose(obs, zero, false, pose);  // every point: the neutral face has no expression to take up
    Eigen::MatrixX3d offsets = Eigen::MatrixX3d::Zero(m_lifted, 3);
    for (int j = 0; j < m_lifted; ++j)
        if (!std::isnan(obs(j, 0))) offsets.row(j) = (fitter.seenAtModelDepth(obs.row(j).transpose(), j, pose, zero) - fitter.model(j, zero)).transpose();
    fitter.setOffsets(offsets);
    state.previous = pose, state.w = zero, state.hasNeutral = true;
}

Result<bool> LandmarkLifter::lift(const Eigen::Ref<const Eigen::RowVectorXd>& points, LiftedFrame& out) {
    State& state = *m_state;
    out.markers.setConstant(m_labels.size(), 3, kNaN);
    out.pose = Eigen::Isometry3d::Identity();
    out.pose.translation().setConstant(kNaN);
    out.reprojectionPx = kNaN;
    if (!hasFace(points)) {
        state.previousHadFace = false;
        return false;
    }
    if (!state.hasNeutral) setNeutral(points);
    FrameFitter& fitter = *state.fitter;
    const int K = fitter.shapeCount();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(K);
    const Eigen::MatrixX2d obs = observed(points);
    // From the previous frame's pose; after a frame without a face (a cut, the face back in
    // view) also from a fresh guess, keeping the better.
    std::vector<Pose> starts{state.previous};
    if (!state.previousHadFace) starts.push_back(fitter.initialPose(obs));
    Pose best;
    Eigen::VectorXd bestW = state.w;
    double bestError = std::numeric_limits<double>::infinity();
    for (Pose pose : starts) {
        Eigen::VectorXd wk = state.previousHadFace ? state.w : zero;
        for (int it = 0; it < state.iterations; ++it) {
            fitter.fitPose(obs, wk, true, pose);  // the rigid points: on all, the pose takes up some of the expression (docs/VIDEO.md)
            if (K == 0) break;
            if (auto solved = fitter.fitWeights(obs, pose, wk); !solved) return solved.error();
        }
        if (K > 0) fitter.fitPose(obs, wk, true, pose);
        const double e = fitter.error(obs, pose, wk, false);
        if (e < bestError) bestError = e, best = pose, bestW = wk;
    }
    state.previous = best, state.w = bestW, state.previousHadFace = true;
    out.reprojectionPx = bestError;
    out.weights = state.w;
    out.pose.linear() = best.R, out.pose.translation() = best.t;
    for (int j = 0; j < m_lifted; ++j)  // the rig's landmark moved as the face moved
        if (!std::isnan(obs(j, 0))) out.markers.row(j) = fitter.seenAtModelDepth(obs.row(j).transpose(), j, best, state.w).transpose() - fitter.offset(j);
    return true;
}

Result<LiftedTake> liftLandmarks(const RigRuntime& rig, const LandmarkTrack& track, const LiftOptions& options, const std::string& trackName) {
    auto created = LandmarkLifter::create(rig, track.labels, track.width, track.height, track.fovDegrees, options, trackName);
    if (!created) return created.error();
    LandmarkLifter& lifter = *created;
    LiftedTake lifted;
    lifted.fovDegrees = lifter.fovDegrees();
    const int frames = track.frameCount();
    int neutral = options.neutralFrame;
    if (neutral < 0) {
        for (int k = 0; k < frames && neutral < 0; ++k)
            if (lifter.hasFace(track.points.row(k))) neutral = k;
        if (neutral < 0) return makeError(ErrorCode::InvalidInput, trackName + ": no frame has a face");
    } else if (neutral >= frames) {
        return makeOptionError(ErrorCode::InvalidInput, "neutralFrame",
                               "frame " + std::to_string(neutral) + " is past the last of " + trackName + " (" + std::to_string(frames) + " frames)");
    } else if (!lifter.hasFace(track.points.row(neutral))) {
        return makeOptionError(ErrorCode::InvalidInput, "neutralFrame", "frame " + std::to_string(neutral) + " of " + trackName + " has no face");
    }
    lifted.neutralFrame = neutral;
    lifter.setNeutral(track.points.row(neutral));
    lifted.markers.labels = lifter.labels();
    lifted.markers.positions = Eigen::MatrixXd::Constant(frames, 3 * lifted.markers.markerCount(), kNaN);
    lifted.markers.rateHz = track.rateHz;
    lifted.weights = Eigen::MatrixXd::Zero(frames, lifter.shapeCount());
    lifted.reprojectionPx.assign(static_cast<size_t>(frames), kNaN);
    lifted.poses.resize(static_cast<size_t>(frames));
    LiftedFrame frame;
    for (int k = 0; k < frames; ++k) {
        auto got = lifter.lift(track.points.row(k), frame);
        if (!got) return prefixed(got.error(), trackName + ": frame " + std::to_string(k) + ": ");
        lifted.poses[static_cast<size_t>(k)] = frame.pose;
        lifted.reprojectionPx[static_cast<size_t>(k)] = frame.reprojectionPx;
        if (!*got) {
            ++lifted.framesWithoutFace;
            continue;
        }
        lifted.weights.row(k) = frame.weights.transpose();
        for (int j = 0; j < lifted.markers.markerCount(); ++j) lifted.markers.positions.block<1, 3>(k, 3 * j) = frame.markers.row(j);
    }
    return lifted;
}

}  // namespace fd
