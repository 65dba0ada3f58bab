// Bases from files: OBJ folders, glTF files facedrive writes read back (names, deltas,
// the weights' animation), a basis found on another export of its mesh by position, and
// the errors of bases that do not fit.
#include <facedrive/io/blendshape_files.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numeric>

#include <unistd.h>

#include <facedrive/core/atomic_file.h>
#include <facedrive/io/gltf_export.h>
#include <facedrive/io/gltf_mesh.h>
#include <facedrive/io/weight_tracks.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/toolkit/demo_face.h>
#include <facedrive/toolkit/procedural_mesh.h>
#include "support/test_rigs.h"

namespace fd {
namespace {

namespace fs = std::filesystem;

fs::path tempFolder(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("facedrive_basis_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

double worstDifference(const Eigen::MatrixX3d& a, const Eigen::MatrixX3d& b) { return (a - b).cwiseAbs().maxCoeff(); }

TEST(BlendshapeFiles, AnObjFolderGivesOneShapePerFileNamedByItsStem) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(20);
    const BlendshapeSet basis = test::smoothBasis(face.mesh, 3);
    const fs::path dir = tempFolder("obj");
    for (size_t k = 0; k < basis.names.size(); ++k)
        ASSERT_TRUE(writeFileAtomically((dir / (basis.names[k] + ".obj")).string(), formatObj(face.mesh.vertices + basis.deltas[k], face.mesh.triangles)).ok());
    auto read = readBlendshapes(dir.string(), face.mesh);
    ASSERT_TRUE(read.ok()) << read.error().message;
    ASSERT_EQ(read->names, (std::vector<std::string>{"shape0_L", "shape0_R", "shape1_L"}));  // sorted by file name
    for (size_t k = 0; k < 3; ++k) EXPECT_LT(worstDifference(read->deltas[k], basis.deltas[k]), 1e-9);
    // A shape of another mesh: refused, naming the file.
    Eigen::MatrixX3d fewer = face.mesh.vertices.topRows(face.mesh.vertexCount() - 2);
    ASSERT_TRUE(writeFileAtomically((dir / "wrong.obj").string(), formatObj(fewer, Eigen::MatrixX3i(face.mesh.triangles.topRows(3)))).ok());
    auto wrong = readBlendshapes(dir.string(), face.mesh);
    ASSERT_FALSE(wrong.ok());
    EXPECT_NE(wrong.error().message.find("wrong.obj: " + std::to_string(face.mesh.vertexCount() - 2) + " vertices"), std::string::npos)
        << wrong.error().message;
    fs::remove_all(dir);
}

/// A .glb of `mesh` whose targets are `basis`, playing `weights` (frames x K).
std::string glbOf(const Mesh& mesh, const BlendshapeSet& basis, const std::vector<std::vector<float>>& weights, const fs::path& path) {
    Rig rig = test::buildRig(mesh, toolkit::spreadFeatures(mesh, 8), {}, &basis);
    std::vector<std::vector<float>> frames;
    for (const auto& w : weights) {
        std::vector<float> p(3 * static_cast<size_t>(mesh.vertexCount()));
        for (int v = 0; v < mesh.vertexCount(); ++v)
            for (int c = 0; c < 3; ++c) {
                double x = mesh.vertices(v, c);
                for (size_t k = 0; k < w.size(); ++k) x += w[k] * basis.deltas[k](v, c);
                p[3 * v + c] = static_cast<float>(x);
            }
        frames.push_back(std::move(p));
    }
    GltfExportOptions options;
    options.rateHz = 30;
    options.metresPerUnit = 1.0;  // the mesh's units are the file's
    auto bytes = formatGlbWithBlendshapes(mesh, frames, rig.runtime.tables.blendshapes, basis.names, weights, options, path.string());
    EXPECT_TRUE(bytes.ok()) << (bytes.ok() ? "" : bytes.error().message);
    EXPECT_TRUE(writeFileAtomically(path.string(), *bytes).ok());
    return *bytes;
}

TEST(BlendshapeFiles, AGlbFacedriveWritesReadsBackAsTheSameBasisAndWeights) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(20);
    const BlendshapeSet basis = test::smoothBasis(face.mesh, 4);
    const std::vector<std::vector<float>> weights = {{0, 0, 0, 0}, {0.5f, 0, 1, 0.25f}, {1, 0.2f, 0, 0}};
    const fs::path path = tempFolder("glb") / "face.glb";
    glbOf(face.mesh, basis, weights, path);
    auto gltf = readGltfMesh(path.string());
    ASSERT_TRUE(gltf.ok()) << gltf.error().message;
    ASSERT_EQ(gltf->mesh.vertexCount(), face.mesh.vertexCount());
    EXPECT_LT(worstDifference(gltf->mesh.vertices, face.mesh.vertices), 1e-5);
    ASSERT_EQ(gltf->targetNames, basis.names);  // no correctives: the frames are the shapes' own
    for (size_t k = 0; k < 4; ++k) EXPECT_LT(worstDifference(gltf->targets[k], basis.deltas[k]), 1e-5) << basis.names[k];
    auto track = readWeightTrack(path.string());
    ASSERT_TRUE(track.ok()) << track.error().message;
    ASSERT_EQ(track->weights.rows(), 3);
    for (int t = 0; t < 3; ++t)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(track->weights(t, k), weights[t][k], 1e-6);
    auto read = readBlendshapes(path.string(), face.mesh);
    ASSERT_TRUE(read.ok()) << read.error().message;
    EXPECT_LT(worstDifference(read->deltas[2], basis.deltas[2]), 1e-5);
    fs::remove_all(path.parent_path());
}

// The mesh exported elsewhere: its vertices reordered, in millimetres, turned +Z up. The
// basis finds each of them by position and turns and scales its deltas with them.
TEST(BlendshapeFiles, ABasisFindsItsVerticesInAnotherExportOfTheMesh) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(20);
    const BlendshapeSet basis = test::smoothBasis(face.mesh, 3);
    const fs::path path = tempFolder("export") / "face.glb";
    glbOf(face.mesh, basis, {{0, 0, 0}, {1, 1, 1}}, path);
    const int nv = face.mesh.vertexCount();
    Eigen::Matrix3d turn;  // +Y up to +Z up
    turn << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    Mesh other;
    other.vertices.resize(nv, 3);
    int step = 7;
    while (std::gcd(step, nv) != 1) ++step;
    std::vector<int> order(nv);
    for (int v = 0; v < nv; ++v) order[v] = (step * v + 3) % nv;  // a permutation: step and nv coprime
    for (int v = 0; v < nv; ++v) other.vertices.row(v) = 10.0 * (turn * face.mesh.vertices.row(order[v]).transpose()).transpose();
    other.triangles = face.mesh.triangles;  // not read by the matching
    auto read = readBlendshapes(path.string(), other);
    ASSERT_TRUE(read.ok()) << read.error().message;
    for (int v = 0; v < nv; v += 17)
        for (size_t k = 0; k < 3; ++k) {
            const Eigen::RowVector3d expected = 10.0 * (turn * basis.deltas[k].row(order[v]).transpose()).transpose();
            EXPECT_LT((read->deltas[k].row(v) - expected).norm(), 1e-4) << "vertex " << v << " shape " << k;
        }
    // Another mesh altogether is not a match.
    const Mesh sphere = toolkit::makeIcosphere(1.0, 3);
    auto refused = readBlendshapes(path.string(), sphere);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("its mesh is not this mesh"), std::string::npos) << refused.error().message;
    fs::remove_all(path.parent_path());
}

}  // namespace
}  // namespace fd
