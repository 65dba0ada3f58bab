#include <facedrive/toolkit/demo_face.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace fd::toolkit {
namespace {

// Face parameter domain u in [-1, 1] (right to left), v in [-1.2, 1.2] (chin to forehead).
// Holes are whole quads, in runs of equal width on adjacent rows, so that no vertex is
// pinched between two parts of a hole (which would split its boundary loop).
constexpr double kMouthV = -0.435, kMouthHalfWidth = 0.32;
constexpr double kEyeU = 0.38, kEyeV = 0.3, kEyeHalfWidth = 0.15, kEyeHalfHeight = 0.045;

bool quadIsHole(double u, double v, double rowHeight) {
    if (std::abs(v - kMouthV) < 0.5 * rowHeight && std::abs(u) < kMouthHalfWidth) return true;  // one row: a slit
    return std::abs(v - kEyeV) < std::max(kEyeHalfHeight, 0.5 * rowHeight) && std::abs(std::abs(u) - kEyeU) < kEyeHalfWidth;
}

Eigen::Vector3d facePoint(double u, double v) {
    const double x = 7.0 * u, y = 9.0 * v;
    double z = 6.0 * std::sqrt(std::max(0.02, 1.0 - 0.75 * u * u - 0.35 * v * v));
    z += 1.8 * std::exp(-(u * u / 0.012 + std::pow(v - 0.02, 2) / 0.06));                             // nose
    z += 0.5 * std::exp(-(std::pow(v - 0.52, 2) / 0.01)) * (1.0 - 0.5 * u * u);                       // brow ridge
    z += 0.6 * std::exp(-(u * u / 0.08 + std::pow(v + 0.85, 2) / 0.02));                              // chin
    z -= 0.7 * std::exp(-(std::pow(std::abs(u) - kEyeU, 2) / 0.02 + std::pow(v - kEyeV, 2) / 0.02));  // eye sockets
    return {x, y, z};
}

struct NamedSpot {
    const char* name;
    double u, v;
};

// Feature layout, in the spirit of a 40-60 marker facial capture.
const NamedSpot kSpots[] = {
    {"ForeHead_M", 0.0, 0.9},     {"ForeHead_L", 0.4, 0.88},       {"ForeHead_R", -0.4, 0.88},       {"Temple_L", 0.82, 0.45},
    {"Temple_R", -0.82, 0.45},    {"Brow_Inner_L", 0.17, 0.55},    {"Brow_Inner_R", -0.17, 0.55},    {"Brow_Mid_L", 0.38, 0.6},
    {"Brow_Mid_R", -0.38, 0.6},   {"Brow_Outer_L", 0.6, 0.55},     {"Brow_Outer_R", -0.6, 0.55},     {"Lid_Upper_L", 0.38, 0.35},
    {"Lid_Upper_R", -0.38, 0.35}, {"Lid_Lower_L", 0.38, 0.25},     {"Lid_Lower_R", -0.38, 0.25},     {"Eye_Inner_L", 0.22, 0.3},
    {"Eye_Inner_R", -0.22, 0.3},  {"Eye_Outer_L", 0.54, 0.3},      {"Eye_Outer_R", -0.54, 0.3},      {"NoseTop", 0.0, 0.35},
    {"NoseTip", 0.0, 0.02},       {"Nostril_L", 0.13, -0.12},      {"Nostril_R", -0.13, -0.12},      {"Cheek_L", 0.55, -0.05},
    {"Cheek_R", -0.55, -0.05},    {"CheekLow_L", 0.68, -0.4},      {"CheekLow_R", -0.68, -0.4},      {"UpperLip_M", 0.0, -0.41},
    {"UpperLip_L", 0.16, -0.41},  {"UpperLip_R", -0.16, -0.41},    {"LowerLip_M", 0.0, -0.46},       {"LowerLip_L", 0.16, -0.46},
    {"LowerLip_R", -0.16, -0.46}, {"MouthCorner_L", 0.34, -0.435}, {"MouthCorner_R", -0.34, -0.435}, {"Chin_M", 0.0, -0.82},
    {"Jaw_L", 0.42, -0.75},       {"Jaw_R", -0.42, -0.75},         {"JawBack_L", 0.78, -0.7},        {"JawBack_R", -0.78, -0.7},
};

double bump(double t, double start, double end) {
    if (t <= start || t >= end) return 0.0;
    return std::pow(std::sin(std::numbers::pi * (t - start) / (end - start)), 2);
}

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

DemoFace makeDemoFace(int rows) {
    const int cols = std::max(8, static_cast<int>(rows / 1.2));
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector2d> params;
    for (int r = 0; r <= rows; ++r)
        for (int c = 0; c <= cols; ++c) {
            const double u = -1.0 + 2.0 * c / cols, v = -1.2 + 2.4 * r / rows;
            params.emplace_back(u, v);
            points.push_back(facePoint(u, v));
        }
    const double rowHeight = 2.4 / rows;
    std::vector<Eigen::Vector3i> triangles;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int a = r * (cols + 1) + c, b = a + 1, d = a + cols + 1, e = d + 1;
            const Eigen::Vector2d center = 0.25 * (params[a] + params[b] + params[d] + params[e]);
            if (quadIsHole(center.x(), center.y(), rowHeight)) continue;
            if ((r + c) % 2) {
                triangles.emplace_back(a, b, e);
                triangles.emplace_back(a, e, d);
            } else {
                triangles.emplace_back(a, b, d);
                triangles.emplace_back(b, e, d);
            }
        }
    // Drop vertices left inside the holes, keeping the order of the others.
    std::vector<int> newIndex(points.size(), -1);
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) newIndex[t[k]] = 0;
    DemoFace face;
    std::vector<int> oldOf;
    for (size_t v = 0; v < points.size(); ++v)
        if (newIndex[v] == 0) newIndex[v] = static_cast<int>(oldOf.size()), oldOf.push_back(static_cast<int>(v));
    face.mesh.vertices.resize(static_cast<int>(oldOf.size()), 3);
    for (size_t v = 0; v < oldOf.size(); ++v) face.mesh.vertices.row(static_cast<int>(v)) = points[oldOf[v]];
    face.mesh.triangles.resize(static_cast<int>(triangles.size()), 3);
    for (size_t f = 0; f < triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) face.mesh.triangles(static_cast<int>(f), k) = newIndex[triangles[f][k]];

    for (const NamedSpot& spot : kSpots) {
        int best = -1;
        double bestDistance = 1e300;
        for (size_t v = 0; v < oldOf.size(); ++v) {
            const double d = (params[oldOf[v]] - Eigen::Vector2d(spot.u, spot.v)).squaredNorm();
            if (d < bestDistance) bestDistance = d, best = static_cast<int>(v);
        }
        face.features.push_back({spot.name, best});
    }
    face.stabilize = {"ForeHead_M", "ForeHead_L", "ForeHead_R", "Temple_L", "Temple_R", "NoseTop"};
    return face;
}

Eigen::MatrixX3d demoFeatureMotion(const DemoFace& face, double t) {
    const double jaw = bump(t, 0.05, 0.45), smile = bump(t, 0.35, 0.8), brow = bump(t, 0.55, 0.95);
    const double blink = bump(t, 0.25, 0.31) + bump(t, 0.8, 0.86);
    Eigen::MatrixX3d s = Eigen::MatrixX3d::Zero(static_cast<Eigen::Index>(face.features.size()), 3);
    for (size_t i = 0; i < face.features.size(); ++i) {
        const std::string& name = face.features[i].name;
        const double side = name.back() == 'L' ? 1.0 : name.back() == 'R' ? -1.0 : 0.0;
        Eigen::RowVector3d d = Eigen::RowVector3d::Zero();
        if (startsWith(name, "LowerLip")) d += jaw * Eigen::RowVector3d(0, -1.3, -0.2);
        if (startsWith(name, "Chin")) d += jaw * Eigen::RowVector3d(0, -1.6, -0.3);
        if (startsWith(name, "Jaw_")) d += jaw * Eigen::RowVector3d(0, -1.2, -0.2);
        if (startsWith(name, "JawBack")) d += jaw * Eigen::RowVector3d(0, -0.5, -0.1);
        if (startsWith(name, "MouthCorner")) d += jaw * Eigen::RowVector3d(0, -0.6, 0) + smile * Eigen::RowVector3d(0.6 * side, 0.5, -0.2);
        if (startsWith(name, "UpperLip")) d += smile * Eigen::RowVector3d(0.2 * side, 0.15, 0);
        if (startsWith(name, "Cheek")) d += smile * Eigen::RowVector3d(0.15 * side, 0.35, 0.15);
        if (startsWith(name, "Brow")) d += brow * Eigen::RowVector3d(0, 0.7, 0.05);
        if (startsWith(name, "Lid_Upper")) d += blink * Eigen::RowVector3d(0, -0.95, 0.05);
        if (startsWith(name, "Lid_Lower")) d += blink * Eigen::RowVector3d(0, 0.1, 0);
        s.row(static_cast<Eigen::Index>(i)) = d;
    }
    return s;
}

MarkerSet makeDemoCapture(const DemoFace& face, int frames, double rateHz) {
    const Eigen::Index n = static_cast<Eigen::Index>(face.features.size());
    Eigen::MatrixX3d rest(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) rest.row(i) = face.mesh.vertices.row(face.features[i].vertex);
    // The actor: 8% larger, standing elsewhere in the capture volume.
    const double scale = 1.08;
    const Eigen::RowVector3d offset(3.0, 150.0, -20.0);
    MarkerSet capture;
    for (const auto& f : face.features) capture.labels.push_back(f.name);
    capture.positions.resize(frames, 3 * n);
    capture.rateHz = rateHz;
    capture.units = "cm";
    const Eigen::RowVector3d pivot = rest.colwise().mean();
    for (int k = 0; k < frames; ++k) {
        const double t = frames > 1 ? k / double(frames - 1) : 0.0;
        const Eigen::MatrixX3d s = demoFeatureMotion(face, t);
        // Head motion for stabilisation to remove: a nod and a turn of up to 5 degrees, a sway.
        const double nod = 0.087 * std::sin(2 * std::numbers::pi * t), turn = 0.06 * std::sin(4 * std::numbers::pi * t);
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(nod, Eigen::Vector3d::UnitX())).toRotationMatrix();
        const Eigen::RowVector3d sway(1.5 * std::sin(2 * std::numbers::pi * t), 0.0, 0.8 * std::sin(std::numbers::pi * t));
        for (Eigen::Index i = 0; i < n; ++i) {
            const Eigen::RowVector3d p = rest.row(i) + s.row(i);
            capture.positions.block<1, 3>(k, 3 * i) = scale * ((p - pivot) * R.transpose() + pivot + sway) + offset;
        }
    }
    return capture;
}

DemoFace makeDemoFaceOfSize(int vertices) { return makeDemoFace(std::max(8, static_cast<int>(std::lround(std::sqrt(vertices / 0.83))))); }

std::vector<FeaturePoint> spreadFeatures(const Mesh& mesh, int n) {
    std::vector<FeaturePoint> features;
    Eigen::VectorXd nearest = Eigen::VectorXd::Constant(mesh.vertexCount(), 1e300);
    int next = 0;
    for (int k = 0; k < n; ++k) {
        features.push_back({std::string("B").append(std::to_string(k)), next});
        nearest = nearest.cwiseMin((mesh.vertices.rowwise() - mesh.vertices.row(next)).rowwise().norm());
        nearest.maxCoeff(&next);
    }
    return features;
}

}  // namespace fd::toolkit
