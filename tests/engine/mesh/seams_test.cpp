// Seams: vertices at one position are one surface point for the precompute, and a mesh
// cut along seams deforms exactly like its welded twin.
#include <gtest/gtest.h>

#include <facedrive/core/missing_samples.h>
#include <facedrive/mesh/mesh_check.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/seams.h>
#include <facedrive/runtime/cpu_evaluator.h>
#include <facedrive/runtime/frame_params.h>
#include <facedrive/toolkit/demo_face.h>
#include "support/lab_capture.h"
#include "support/test_rigs.h"

namespace fd {
namespace {

TEST(Seams, CoincidentVerticesAreOneSurfacePoint) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(30);
    std::vector<int> copyOf;
    const Mesh cut = test::cutAlongSeam(face.mesh, copyOf);
    ASSERT_GT(copyOf.size(), 10u);
    std::vector<int> component;
    EXPECT_GT(connectedComponents(cut, component), connectedComponents(face.mesh, component));  // the seam cuts it

    const SurfacePoints points = findSurfacePoints(cut);
    EXPECT_EQ(points.pointCount(), face.mesh.vertexCount());
    EXPECT_EQ(points.seamPoints, static_cast<int>(copyOf.size()));
    for (int v = 0; v < face.mesh.vertexCount(); ++v) EXPECT_EQ(points.pointOfVertex[v], v);
    for (size_t k = 0; k < copyOf.size(); ++k) EXPECT_EQ(points.pointOfVertex[face.mesh.vertexCount() + k], copyOf[k]);
    const Mesh welded = weldSeams(cut, points);
    EXPECT_EQ(welded.vertices, face.mesh.vertices);
    EXPECT_EQ(welded.triangles, face.mesh.triangles);

    const MeshReport report = describeMesh(cut);
    EXPECT_EQ(report.seamPoints, static_cast<int>(copyOf.size()));
    EXPECT_EQ(report.components, connectedComponents(face.mesh, component));
    EXPECT_GT(report.componentsAsFile, report.components);
    EXPECT_EQ(report.boundaryLoops.size(), describeMesh(face.mesh).boundaryLoops.size());  // the seam is no hole
}

TEST(Seams, NoSeamsWithoutCoincidentVertices) {
    const SurfacePoints points = findSurfacePoints(test::makeCurvedPatch(10));
    EXPECT_FALSE(points.hasSeams());
    EXPECT_EQ(points.pointCount(), 121);
}

TEST(Seams, CutMeshDeformsExactlyLikeItsWeldedTwin) {
    const toolkit::DemoFace face = toolkit::makeDemoFace(30);
    std::vector<int> copyOf;
    const Mesh cut = test::cutAlongSeam(face.mesh, copyOf);
    const BlendshapeSet weldedBasis = test::smoothBasis(face.mesh, 4), seamedBasis = test::smoothBasis(cut, 4);  // by position: twins agree
    const RigRuntime welded = test::buildRuntime(face.mesh, face.features, {}, &weldedBasis);
    const RigRuntime seamed = test::buildRuntime(cut, face.features, {}, &seamedBasis);
    ASSERT_EQ(seamed.tables.vertexCount, cut.vertexCount());
    const int nv = face.mesh.vertexCount();
    auto twinOf = [&](int v) { return v < nv ? v : copyOf[v - nv]; };

    Eigen::MatrixX3d target = welded.featureRest + toolkit::demoFeatureMotion(face, 0.6);
    target.row(3).setConstant(kMissing);  // missing features take the same path on both
    target.row(11).setConstant(kMissing);
    for (DeformationMethod method : kAllMethods) {
        SCOPED_TRACE(methodName(method));
        auto a = prepareFrame(welded, target, method, 0.5);
        auto b = prepareFrame(seamed, target, method, 0.5);
        ASSERT_TRUE(a && b);
        std::vector<float> pa(3 * nv), na(3 * nv), pb(3 * cut.vertexCount()), nb(3 * cut.vertexCount());
        evaluateOnCpu(welded.tables, *a, pa.data(), na.data());
        evaluateOnCpu(seamed.tables, *b, pb.data(), nb.data());
        int different = 0;
        for (int v = 0; v < cut.vertexCount(); ++v)
            for (int c = 0; c < 3; ++c) {
                different += pb[3 * v + c] != pa[3 * twinOf(v) + c];
                different += nb[3 * v + c] != na[3 * twinOf(v) + c];
            }
        EXPECT_EQ(different, 0);
    }
}

}  // namespace
}  // namespace fd
