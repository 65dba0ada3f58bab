#include "support/lab_capture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <Eigen/Geometry>

namespace fd::test {

MarkerSet makeLabCapture(const toolkit::DemoFace& face, int frames, double gapFraction, LabCaptureTruth& truth) {
    const Eigen::Index n = static_cast<Eigen::Index>(face.features.size());
    Eigen::MatrixX3d rest(n + 4, 3);
    for (Eigen::Index i = 0; i < n; ++i) rest.row(i) = face.mesh.vertices.row(face.features[i].vertex);
    // The band: across the forehead, 1.5 cm out from the skin.
    const Eigen::RowVector3d forehead = rest.row(
        std::find_if(face.features.begin(), face.features.end(), [](const FeaturePoint& f) { return f.name == "ForeHead_M"; }) - face.features.begin());
    truth.band = {"Band_L", "Band_ML", "Band_MR", "Band_R"};
    const double across[4] = {-5.0, -1.8, 1.6, 5.2};
    for (int b = 0; b < 4; ++b) rest.row(n + b) = forehead + Eigen::RowVector3d(across[b], 0.6 + 0.3 * b, 1.5 - 0.15 * std::abs(across[b]));

    // Lab: Z up, millimetres, the subject facing a diagonal of the floor, standing elsewhere.
    const Eigen::Matrix3d yUpToZUp = (Eigen::Matrix3d() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();  // +Y -> +Z, +Z -> -Y
    truth.labFromFace.scale = 10.0;
    truth.labFromFace.rotation = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()).toRotationMatrix() * yUpToZUp;
    truth.labFromFace.translation = Eigen::Vector3d(1200.0, -340.0, 1480.0);

    MarkerSet capture;
    for (const auto& f : face.features) capture.labels.push_back(f.name);
    for (const auto& b : truth.band) capture.labels.push_back(b);
    capture.positions.resize(frames, 3 * (n + 4));
    capture.rateHz = 100.0;
    capture.units = "mm";
    capture.upAxis = Eigen::Vector3d::UnitZ();
    const Eigen::RowVector3d pivot = rest.topRows(n).colwise().mean() - Eigen::RowVector3d(0, 2.0, 6.0);  // inside the head
    truth.headRotation.clear();
    for (int k = 0; k < frames; ++k) {
        const double t = frames > 1 ? k / double(frames - 1) : 0.0;
        const Eigen::MatrixX3d s = toolkit::demoFeatureMotion(face, t);
        const double nod = 0.17 * std::sin(2 * std::numbers::pi * t), turn = 0.12 * std::sin(3 * std::numbers::pi * t);
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(nod, Eigen::Vector3d::UnitX())).toRotationMatrix();
        const Eigen::RowVector3d move(3.0 * std::sin(2 * std::numbers::pi * t), 1.0 * std::sin(std::numbers::pi * t), -1.5 * std::sin(std::numbers::pi * t));
        truth.headRotation.push_back(R);
        for (Eigen::Index i = 0; i < n + 4; ++i) {
            const Eigen::RowVector3d p = rest.row(i) + (i < n ? Eigen::RowVector3d(s.row(i)) : Eigen::RowVector3d::Zero());
            capture.positions.block<1, 3>(k, 3 * i) = truth.labFromFace.apply((p - pivot) * R.transpose() + pivot + move);
        }
    }
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (int k = 1; k < frames; ++k)
        for (Eigen::Index i = 0; i < n + 4; ++i)
            if (uniform(random) < gapFraction) capture.positions.block<1, 3>(k, 3 * i).setConstant(std::numeric_limits<double>::quiet_NaN());
    return capture;
}

Mesh cutAlongSeam(const Mesh& mesh, std::vector<int>& copyOf) {
    const int nv = mesh.vertexCount();
    std::vector<int> side(static_cast<size_t>(mesh.triangleCount()));
    std::vector<int> seenSides(static_cast<size_t>(nv), 0);  // bit 0: left, bit 1: right
    for (int t = 0; t < mesh.triangleCount(); ++t) {
        double x = 0;
        for (int c = 0; c < 3; ++c) x += mesh.vertices(mesh.triangles(t, c), 0);
        side[t] = x > 0 ? 1 : 0;
        for (int c = 0; c < 3; ++c) seenSides[mesh.triangles(t, c)] |= 1 << side[t];
    }
    std::vector<int> copy(static_cast<size_t>(nv), -1);
    copyOf.clear();
    for (int v = 0; v < nv; ++v)
        if (seenSides[v] == 3) copy[v] = nv + static_cast<int>(copyOf.size()), copyOf.push_back(v);
    Mesh cut;
    cut.vertices.resize(nv + static_cast<int>(copyOf.size()), 3);
    cut.vertices.topRows(nv) = mesh.vertices;
    for (size_t k = 0; k < copyOf.size(); ++k) cut.vertices.row(nv + static_cast<int>(k)) = mesh.vertices.row(copyOf[k]);
    cut.triangles = mesh.triangles;
    for (int t = 0; t < mesh.triangleCount(); ++t)
        for (int c = 0; c < 3; ++c)
            if (side[t] == 1 && copy[mesh.triangles(t, c)] >= 0) cut.triangles(t, c) = copy[mesh.triangles(t, c)];
    return cut;
}

}  // namespace fd::test
