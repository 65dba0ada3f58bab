#include <facedrive/runtime/rig_tables.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace fd {

void fillPaddedRest(RigTables& t) {
    const int padded = (t.vertexCount + 15) / 16 * 16;
    for (auto* axis : {&t.restX, &t.restY, &t.restZ}) axis->assign(static_cast<size_t>(padded), 0.0f);
    for (int p = 0; p < padded && t.vertexCount > 0; ++p) {
        const size_t q = static_cast<size_t>(std::min(p, t.vertexCount - 1));
        t.restX[p] = t.restPositions[3 * q], t.restY[p] = t.restPositions[3 * q + 1], t.restZ[p] = t.restPositions[3 * q + 2];
    }
}

Result<void> compactBiharmonicTables(RigTables& t) {
    if (t.biharmonicWeight.empty()) return makeError(ErrorCode::Unsupported, "compact tables: the rig was built without the biharmonic weights");
    if (t.featureCount > 65536)
        return makeError(ErrorCode::Unsupported, "compact tables: " + std::to_string(t.featureCount) + " features do not fit 16-bit indices");
    float scale = 0.0f;
    for (float w : t.biharmonicWeight) scale = std::max(scale, std::abs(w));
    t.biharmonicWeightScale = scale > 0.0f ? scale / 32767.0f : 1.0f;  // one snorm16 step
    t.biharmonicCompact.resize(t.biharmonicWeight.size());
    for (size_t i = 0; i < t.biharmonicWeight.size(); ++i) {
        const long q = std::clamp(std::lround(t.biharmonicWeight[i] / t.biharmonicWeightScale), -32767L, 32767L);
        t.biharmonicCompact[i] =
            (static_cast<uint32_t>(static_cast<uint16_t>(static_cast<int16_t>(q))) << 16) | static_cast<uint32_t>(t.biharmonicFeature[i] & 0xFFFF);
    }
    return {};
}

}  // namespace fd
