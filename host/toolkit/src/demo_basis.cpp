#include <facedrive/toolkit/demo_basis.h>

#include <cmath>
#include <string>

namespace fd::toolkit {

BlendshapeSet makeDemoBasis(const Mesh& mesh, int shapes, double radius) {
    BlendshapeSet set;
    set.source = "the procedural basis";
    const Eigen::RowVector3d lo = mesh.vertices.colwise().minCoeff(), hi = mesh.vertices.colwise().maxCoeff();
    const double size = (hi - lo).norm();
    for (int k = 0; k < shapes; ++k) {
        const double u = (k + 0.5) / shapes;
        const Eigen::RowVector3d center = lo + Eigen::RowVector3d(u, std::fmod(0.37 + 0.61 * k, 1.0), 0.5).cwiseProduct(hi - lo);
        const Eigen::RowVector3d direction = Eigen::RowVector3d(std::sin(1.3 * k), std::cos(0.7 * k), 0.5).normalized();
        Eigen::MatrixX3d d(mesh.vertexCount(), 3);
        for (int v = 0; v < mesh.vertexCount(); ++v) {
            const double r = (mesh.vertices.row(v) - center).norm() / (radius * size);
            d.row(v) = r > 3 ? Eigen::RowVector3d::Zero() : Eigen::RowVector3d(0.05 * size * std::exp(-r * r) * direction);
        }
        set.names.push_back("shape" + std::to_string(k / 2) + (k % 2 ? "_R" : "_L"));
        set.deltas.push_back(std::move(d));
    }
    return set;
}

}  // namespace fd::toolkit
