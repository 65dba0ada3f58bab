#pragma once
/// \file blendshape_basis.h
/// A face's own expressions, as the per-frame solve reads them: each blendshape's motion
/// of the rig's features, and which shapes mirror each other. The evaluators read the
/// shapes' motion of every vertex from the rig's tables (BlendshapeTable, rig_tables.h).

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace fd {

struct BlendshapeBasis {
    std::vector<std::string> names;  ///< K shape names, as the basis gave them
    /// 3n x K: row 3i + c is feature i's displacement along axis c at weight 1 (rig units).
    Eigen::MatrixXd featureDeltas;
    /// Shapes that mirror each other (names ending _L/_R, _l/_r, .L/.R), for the symmetry term.
    std::vector<std::pair<int, int>> mirrorPairs;
    /// K x K, featureDeltas^T featureDeltas: the data term with every feature present.
    Eigen::MatrixXd gram;

    int shapeCount() const { return static_cast<int>(names.size()); }
    bool empty() const { return names.empty(); }
    /// The mean of gram's diagonal: the regularisers are stated relative to it, so that
    /// their strengths do not depend on the rig's units or the number of features.
    double scale() const;
    /// Fills gram and mirrorPairs from names and featureDeltas.
    void finish();
};

/// The shape paired with `name` by its side: "mouthSmile_L" <-> "mouthSmile_R" (also _l/_r
/// and Blender's .L/.R); empty when the name has no side. "Left"/"Right" endings are not
/// sides: ARKit's jawLeft and mouthLeft are directions.
std::string mirroredShapeName(const std::string& name);

}  // namespace fd
