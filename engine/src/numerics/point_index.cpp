#include <facedrive/numerics/point_index.h>

#include <nanoflann.hpp>

namespace fd {

struct PointIndex::Tree {
    using Adaptor = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixX3d, 3, nanoflann::metric_L2_Simple>;
    explicit Tree(const Eigen::MatrixX3d& points) : adaptor(3, std::cref(points), 16) { adaptor.index->buildIndex(); }
    Adaptor adaptor;
};

PointIndex::PointIndex(const Eigen::MatrixX3d& points) : m_tree(std::make_unique<Tree>(points)) {}
PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

int PointIndex::nearest(const Eigen::Vector3d& query, double* squaredDistance) const {
    Eigen::Index index = -1;
    double d2 = 0;
    m_tree->adaptor.index->knnSearch(query.data(), 1, &index, &d2);
    if (squaredDistance) *squaredDistance = d2;
    return static_cast<int>(index);
}

std::vector<int> PointIndex::within(const Eigen::Vector3d& query, double radius) const {
    std::vector<std::pair<Eigen::Index, double>> matches;
    m_tree->adaptor.index->radiusSearch(query.data(), radius * radius, matches, nanoflann::SearchParams(32, 0, false));
    std::vector<int> rows;
    rows.reserve(matches.size());
    for (const auto& [row, d2] : matches) rows.push_back(static_cast<int>(row));
    return rows;
}

}  // namespace fd
