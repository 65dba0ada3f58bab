#include <facedrive/deform/rig_tables.h>

#include <algorithm>

namespace fd {

void fillPaddedRest(RigTables& t) {
    const int padded = (t.vertexCount + 15) / 16 * 16;
    for (auto* axis : {&t.restX, &t.restY, &t.restZ}) axis->assign(static_cast<size_t>(padded), 0.0f);
    for (int p = 0; p < padded && t.vertexCount > 0; ++p) {
        const size_t q = static_cast<size_t>(std::min(p, t.vertexCount - 1));
        t.restX[p] = t.restPositions[3 * q], t.restY[p] = t.restPositions[3 * q + 1], t.restZ[p] = t.restPositions[3 * q + 2];
    }
}

}  // namespace fd
