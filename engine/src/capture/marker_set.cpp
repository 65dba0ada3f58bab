#include <facedrive/capture/marker_set.h>

#include <cmath>

namespace fd {

int MarkerSet::markerIndex(const std::string& label) const {
    for (size_t i = 0; i < labels.size(); ++i)
        if (labels[i] == label) return static_cast<int>(i);
    return -1;
}

bool MarkerSet::missing(int frame, int marker) const { return std::isnan(positions(frame, 3 * marker)); }

long MarkerSet::missingCount() const {
    long count = 0;
    for (int k = 0; k < frameCount(); ++k)
        for (int m = 0; m < markerCount(); ++m) count += missing(k, m);
    return count;
}

}  // namespace fd
