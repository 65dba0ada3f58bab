#include <facedrive/runtime/rig_runtime.h>

namespace fd {

int RigRuntime::featureIndex(const std::string& name) const {
    for (size_t i = 0; i < features.size(); ++i)
        if (features[i].name == name) return static_cast<int>(i);
    return -1;
}

bool RigRuntime::supports(DeformationMethod method) const {
    switch (method) {
        case DeformationMethod::Grbf: return grbf.has_value() && !tables.grbfDistance.empty();
        case DeformationMethod::Biharmonic: return biharmonicEnergy.has_value() && (!tables.biharmonicWeight.empty() || !tables.biharmonicCompact.empty());
        case DeformationMethod::Blendshapes: return !blendshapes.empty() && !tables.blendshapes.empty() && supports(DeformationMethod::Biharmonic);
        case DeformationMethod::BlendshapesOnly: return !blendshapes.empty() && !tables.blendshapes.empty();
        default: return true;
    }
}

}  // namespace fd
