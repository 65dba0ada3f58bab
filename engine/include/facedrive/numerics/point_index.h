#pragma once
/// \file point_index.h
/// Nearest-point queries on a fixed 3D point set (a k-d tree from nanoflann, kept out of
/// this header so that the installed headers do not need it).

#include <memory>
#include <vector>

#include <Eigen/Core>

namespace fd {

class PointIndex {
public:
    /// Indexes the rows of `points`, which must outlive the index and stay unchanged.
    explicit PointIndex(const Eigen::MatrixX3d& points);
    ~PointIndex();
    PointIndex(PointIndex&&) noexcept;
    PointIndex& operator=(PointIndex&&) noexcept;

    /// Row of the point nearest to `query`; its squared distance in `squaredDistance`.
    int nearest(const Eigen::Vector3d& query, double* squaredDistance = nullptr) const;
    /// Rows of every point within `radius` of `query` (inclusive), in no particular order.
    std::vector<int> within(const Eigen::Vector3d& query, double radius) const;

private:
    struct Tree;
    std::unique_ptr<Tree> m_tree;
};

}  // namespace fd
