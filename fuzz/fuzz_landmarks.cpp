// libFuzzer harness: the landmark file reader (facedrive track's output) on arbitrary bytes.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <facedrive/capture/landmark_track.h>
#include "fuzz_invariants.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto result = fd::parseLandmarkCsv(std::string(reinterpret_cast<const char*>(data), size), fd::fuzz::kName);
    fd::fuzz::checkError(result);
    if (!result.ok()) return 0;
    const fd::LandmarkTrack& t = *result;
    if (t.points.cols() != 2 * t.pointCount() || t.points.rows() != static_cast<Eigen::Index>(t.times.size()))
        fd::fuzz::broken("2 columns per point, a time per frame", std::to_string(t.points.cols()));
    if (t.width < 1 || t.height < 1 || t.width > 32768 || t.height > 32768) fd::fuzz::broken("an image size in range", std::to_string(t.width));
    for (size_t k = 1; k < t.times.size(); ++k)
        if (!(t.times[k] > t.times[k - 1])) fd::fuzz::broken("times increase", std::to_string(k));
    for (Eigen::Index k = 0; k < t.points.rows(); ++k)
        for (int p = 0; p < t.pointCount(); ++p)
            if (std::isnan(t.points(k, 2 * p)) != std::isnan(t.points(k, 2 * p + 1)) || std::isinf(t.points(k, 2 * p)) || std::isinf(t.points(k, 2 * p + 1)))
                fd::fuzz::broken("a point is missing as a whole, never infinite", t.labels[p]);
    if (!std::isfinite(t.rateHz) || t.rateHz < 0) fd::fuzz::broken("a finite, non-negative rate", std::to_string(t.rateHz));
    // What is read is written back as it was read.
    const auto again = fd::parseLandmarkCsv(fd::formatLandmarkCsv(t), fd::fuzz::kName);
    if (!again.ok()) fd::fuzz::broken("a written track reads back", again.error().message);
    if (again->labels != t.labels || again->frameCount() != t.frameCount()) fd::fuzz::broken("the same labels and frames back", "");
    return 0;
}
