#include <facedrive/capture/gap_filling.h>

namespace fd {

GapReport fillShortGaps(MarkerSet& markers, int maxGapFrames) {
    GapReport report;
    const int frames = markers.frameCount();
    for (int m = 0; m < markers.markerCount(); ++m) {
        auto sample = [&](int k) { return Eigen::RowVector3d(markers.positions.block<1, 3>(k, 3 * m)); };
        int k = 0;
        while (k < frames) {
            if (!markers.missing(k, m)) {
                ++k;
                continue;
            }
            const int start = k;
            while (k < frames && markers.missing(k, m)) ++k;
            const int length = k - start, before = start - 1, after = k;
            if (before < 0 || after >= frames || length > maxGapFrames) {
                report.missingSamples += length;
                continue;
            }
            // Hermite end tangents (per frame) from the samples beyond each side when present.
            const Eigen::RowVector3d p0 = sample(before), p1 = sample(after);
            const Eigen::RowVector3d m0 =
                before > 0 && !markers.missing(before - 1, m) ? Eigen::RowVector3d(p0 - sample(before - 1)) : Eigen::RowVector3d((p1 - p0) / (length + 1));
            const Eigen::RowVector3d m1 = after + 1 < frames && !markers.missing(after + 1, m) ? Eigen::RowVector3d(sample(after + 1) - p1)
                                                                                               : Eigen::RowVector3d((p1 - p0) / (length + 1));
            const double span = length + 1;
            for (int g = start; g < after; ++g) {
                const double t = (g - before) / span, t2 = t * t, t3 = t2 * t;
                markers.positions.block<1, 3>(g, 3 * m) =
                    (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * span * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * span * m1;
            }
            report.filledSamples += length;
        }
    }
    return report;
}

}  // namespace fd
