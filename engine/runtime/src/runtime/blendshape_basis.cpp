#include <facedrive/runtime/blendshape_basis.h>

#include <map>

namespace fd {

std::string mirroredShapeName(const std::string& name) {
    // Not "Left"/"Right": ARKit's jawLeft and mouthLeft are directions, not sides.
    static const std::pair<const char*, const char*> sides[] = {{"_L", "_R"}, {"_R", "_L"}, {"_l", "_r"}, {"_r", "_l"}, {".L", ".R"}, {".R", ".L"}};
    for (const auto& [side, other] : sides) {
        const std::string s = side;
        if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) return name.substr(0, name.size() - s.size()) + other;
    }
    return "";
}

double BlendshapeBasis::scale() const {
    if (gram.rows() == 0) return 0.0;
    const double mean = gram.diagonal().mean();
    return mean > 0 ? mean : 1.0;
}

void BlendshapeBasis::finish() {
    gram = featureDeltas.transpose() * featureDeltas;
    mirrorPairs.clear();
    std::map<std::string, int> index;
    for (int k = 0; k < shapeCount(); ++k) index[names[k]] = k;
    for (int k = 0; k < shapeCount(); ++k) {
        const auto other = index.find(mirroredShapeName(names[k]));
        if (other != index.end() && k < other->second) mirrorPairs.emplace_back(k, other->second);
    }
}

}  // namespace fd
