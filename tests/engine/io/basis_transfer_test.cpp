// A template's shapes carried onto other heads, against known answers: the template onto
// itself in other units, axes and vertex order gives its own shapes moved with it; onto a
// smoothly warped, finer copy of itself, the warped template's own shapes within a bound
// the warp sets; and the errors of templates and heads that cannot be used, with nothing
// written.
#include <facedrive/io/basis_transfer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <random>

#include <unistd.h>

#include <Eigen/Geometry>

#include <facedrive/core/atomic_file.h>
#include <facedrive/io/blendshape_files.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/toolkit/demo_basis.h>
#include <facedrive/toolkit/demo_face.h>
#include <facedrive/toolkit/procedural_mesh.h>

namespace fd {
namespace {

namespace fs = std::filesystem;

struct Template {
    Mesh mesh;
    BlendshapeSet shapes;
};

/// The demo face (its mouth and eye holes) with six smooth bumps as shapes, written as
/// face.obj and shapes/NAME.obj under `dir`.
Template writeTemplate(const fs::path& dir) {
    fs::create_directories(dir / "shapes");
    Template t{toolkit::makeDemoFace(40).mesh, {}};
    t.shapes = toolkit::makeDemoBasis(t.mesh, 6, 0.35);
    EXPECT_TRUE(writeFileAtomically((dir / "face.obj").string(), formatObj(t.mesh.vertices, t.mesh.triangles)).ok());
    for (size_t k = 0; k < t.shapes.names.size(); ++k)
        EXPECT_TRUE(
            writeFileAtomically((dir / "shapes" / (t.shapes.names[k] + ".obj")).string(), formatObj(t.mesh.vertices + t.shapes.deltas[k], t.mesh.triangles))
                .ok());
    return t;
}

fs::path tempFolder(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("facedrive_transfer_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

TransferRequest requestFor(const fs::path& dir, const std::string& head, const std::string& out) {
    TransferRequest r;
    r.templatePath = (dir / "face.obj").string();
    r.templateBasis = (dir / "shapes").string();
    r.headPath = (dir / head).string();
    r.outPath = (dir / out).string();
    return r;
}

/// RMS over vertices of the difference, over the RMS of the expected shape.
double relativeError(const Eigen::MatrixX3d& got, const Eigen::MatrixX3d& expected) {
    return std::sqrt((got - expected).rowwise().squaredNorm().mean() / expected.rowwise().squaredNorm().mean());
}

TEST(BasisTransfer, OntoItselfInOtherUnitsAxesAndOrderItGivesItsOwnShapes) {
    const fs::path dir = tempFolder("self");
    const Template t = writeTemplate(dir);
    // The head: the template in millimetres (x10), turned to look along +X, its vertices shuffled.
    const int V = t.mesh.vertexCount();
    std::vector<int> order(V);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(7));  // head vertex i is template vertex order[i]
    std::vector<int> position(V);
    for (int i = 0; i < V; ++i) position[order[i]] = i;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const double scale = 10.0;
    Mesh head;
    head.vertices.resize(V, 3);
    for (int i = 0; i < V; ++i) head.vertices.row(i) = scale * t.mesh.vertices.row(order[i]) * R.transpose() + Eigen::RowVector3d(3, -2, 5);
    head.triangles = t.mesh.triangles.unaryExpr([&](int v) { return position[v]; });
    ASSERT_TRUE(writeFileAtomically((dir / "head.obj").string(), formatObj(head.vertices, head.triangles)).ok());

    auto report = transferBasis(requestFor(dir, "head.obj", "head_shapes"));
    ASSERT_TRUE(report.ok()) << report.error().message;
    EXPECT_GT(report->reached, 0.8);  // all but the rims: a pair on the head's boundary does not pull
    EXPECT_LT(report->residualEdges, 0.01);
    auto shapes = readBlendshapes((dir / "head_shapes").string(), head);
    ASSERT_TRUE(shapes.ok()) << shapes.error().message;
    ASSERT_EQ(shapes->names.size(), t.shapes.names.size());
    for (size_t k = 0; k < t.shapes.names.size(); ++k) {
        const size_t j = std::find(shapes->names.begin(), shapes->names.end(), t.shapes.names[k]) - shapes->names.begin();
        ASSERT_LT(j, shapes->names.size()) << t.shapes.names[k];
        Eigen::MatrixX3d expected(V, 3);
        for (int i = 0; i < V; ++i) expected.row(i) = scale * t.shapes.deltas[k].row(order[i]) * R.transpose();
        // The same surface: registration and correspondence are exact, what is left is the
        // solver's rounding and the OBJ's printed digits (measured 1e-10).
        EXPECT_LT(relativeError(shapes->deltas[j], expected), 1e-6) << t.shapes.names[k];
    }
    fs::remove_all(dir);
}

/// Each triangle split in four at its edges' midpoints.
Mesh subdivide(const Mesh& mesh, const Eigen::MatrixX3d& values, Eigen::MatrixX3d& subdividedValues) {
    std::map<std::pair<int, int>, int> midpoint;
    std::vector<Eigen::RowVector3d> vertices, carried;
    for (int v = 0; v < mesh.vertexCount(); ++v) vertices.push_back(mesh.vertices.row(v)), carried.push_back(values.row(v));
    const auto mid = [&](int a, int b) {
        const auto key = std::minmax(a, b);
        auto [at, inserted] = midpoint.try_emplace({key.first, key.second}, static_cast<int>(vertices.size()));
        if (inserted) vertices.push_back(0.5 * (vertices[a] + vertices[b])), carried.push_back(0.5 * (carried[a] + carried[b]));
        return at->second;
    };
    std::vector<Eigen::RowVector3i> triangles;
    for (int t = 0; t < mesh.triangleCount(); ++t) {
        const int a = mesh.triangles(t, 0), b = mesh.triangles(t, 1), c = mesh.triangles(t, 2);
        const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
        triangles.push_back({a, ab, ca}), triangles.push_back({ab, b, bc}), triangles.push_back({ca, bc, c}), triangles.push_back({ab, bc, ca});
    }
    Mesh out;
    out.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
    subdividedValues.resize(out.vertices.rows(), 3);
    for (size_t i = 0; i < vertices.size(); ++i) out.vertices.row(i) = vertices[i], subdividedValues.row(i) = carried[i];
    out.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
    for (size_t i = 0; i < triangles.size(); ++i) out.triangles.row(i) = triangles[i];
    return out;
}

TEST(BasisTransfer, OntoAWarpedFinerCopyItGivesTheWarpedShapesWithinTheWarpsBound) {
    const fs::path dir = tempFolder("warp");
    const Template t = writeTemplate(dir);
    const double size = (t.mesh.vertices.colwise().maxCoeff() - t.mesh.vertices.colwise().minCoeff()).norm();
    // W(x) = x + a L sin(x / L) per axis, mixed: its Jacobian differs from I by at most
    // `strain` (a = strain / sqrt(3) per entry), a head 5% wider here and narrower there.
    const double strain = 0.05, L = size / 3, a = strain / std::sqrt(3.0);
    const auto warp = [&](const Eigen::RowVector3d& x) {
        return Eigen::RowVector3d(x.x() + a * L * std::sin(x.y() / L), x.y() + a * L * std::sin(x.z() / L), x.z() + a * L * std::sin(x.x() / L));
    };
    Eigen::MatrixX3d ignored;
    Mesh finer = subdivide(t.mesh, t.mesh.vertices, ignored);
    Mesh head = finer;
    for (int v = 0; v < head.vertexCount(); ++v) head.vertices.row(v) = warp(finer.vertices.row(v));
    ASSERT_TRUE(writeFileAtomically((dir / "head.obj").string(), formatObj(head.vertices, head.triangles)).ok());
    auto report = transferBasis(requestFor(dir, "head.obj", "head.glb"));
    ASSERT_TRUE(report.ok()) << report.error().message;
    auto shapes = readBlendshapes((dir / "head.glb").string(), head);
    ASSERT_TRUE(shapes.ok()) << shapes.error().message;
    for (size_t k = 0; k < t.shapes.names.size(); ++k) {
        Eigen::MatrixX3d delta;
        subdivide(t.mesh, t.shapes.deltas[k], delta);
        Eigen::MatrixX3d expected(head.vertexCount(), 3);  // the warped template's own shape
        for (int v = 0; v < head.vertexCount(); ++v) expected.row(v) = warp(finer.vertices.row(v) + delta.row(v)) - head.vertices.row(v);
        // Transfer keeps the template's deformation gradients S where the warped shape has
        // J S J^-1 (J the warp's Jacobian, |J - I| <= strain): the gradients differ by up to
        // 2 strain |S - I|, the displacements by about as much of the shape (measured 0.5 to
        // 0.9 strain on these six).
        EXPECT_LT(relativeError(shapes->deltas[k], expected), 2 * strain) << t.shapes.names[k];
    }
    fs::remove_all(dir);
}

TEST(BasisTransfer, TemplatesAndHeadsThatCannotBeUsedAreRefusedAndNothingIsWritten) {
    const fs::path dir = tempFolder("bad");
    const Template t = writeTemplate(dir);
    TransferRequest noShapes = requestFor(dir, "face.obj", "out.glb");
    noShapes.templateBasis.clear();  // an OBJ has no morph targets of its own
    auto refused = transferBasis(noShapes);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("face.obj"), std::string::npos) << refused.error().message;

    const Mesh flat = toolkit::makeGrid(30, 30, 1.0, 1.0);  // no face on it
    ASSERT_TRUE(writeFileAtomically((dir / "flat.obj").string(), formatObj(flat.vertices, flat.triangles)).ok());
    refused = transferBasis(requestFor(dir, "flat.obj", "out.glb"));
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().option, "landmarks") << refused.error().message;

    ASSERT_TRUE(writeFileAtomically((dir / "nan.obj").string(), "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n").ok());
    refused = transferBasis(requestFor(dir, "nan.obj", "out.glb"));
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("nan.obj"), std::string::npos) << refused.error().message;

    TransferRequest badLandmark = requestFor(dir, "face.obj", "out.glb");
    badLandmark.landmarks = {{0, 1}, {2, 3}, {4, 99999999}};
    refused = transferBasis(badLandmark);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("99999999"), std::string::npos) << refused.error().message;
    EXPECT_FALSE(fs::exists(dir / "out.glb"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace fd
