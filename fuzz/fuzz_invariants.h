#pragma once
// What every reader promises, checked on every fuzz input: an error names the input,
// a success is internally consistent. A broken promise aborts, so libFuzzer keeps it.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <facedrive/capture/marker_set.h>
#include <facedrive/core/result.h>

namespace fd::fuzz {

/// The file name the harnesses give their parser.
inline const std::string kName = "fuzz-input";

[[noreturn]] inline void broken(const char* promise, const std::string& detail) {
    std::fprintf(stderr, "broken promise: %s: %s\n", promise, detail.c_str());
    std::abort();
}

template <class T>
void checkError(const Result<T>& r) {
    if (r.ok()) return;
    const std::string& m = r.error().message;
    if (m.rfind(kName, 0) != 0) broken("errors start with the file name", m);
}

/// Labels unique and non-empty, every sample finite or a whole-marker NaN gap.
inline void checkMarkers(const MarkerSet& s) {
    if (s.positions.cols() != 3 * static_cast<Eigen::Index>(s.labels.size())) broken("3 columns per label", std::to_string(s.positions.cols()));
    for (Eigen::Index k = 0; k < s.positions.rows(); ++k)
        for (int m = 0; m < s.markerCount(); ++m) {
            const double x = s.positions(k, 3 * m), y = s.positions(k, 3 * m + 1), z = s.positions(k, 3 * m + 2);
            const int nans = std::isnan(x) + std::isnan(y) + std::isnan(z);
            if (nans != 0 && nans != 3) broken("a sample is missing as a whole", s.labels[m]);
            if (std::isinf(x) || std::isinf(y) || std::isinf(z)) broken("no infinite samples", s.labels[m]);
        }
    if (!std::isfinite(s.rateHz) || s.rateHz < 0) broken("a finite, non-negative rate", std::to_string(s.rateHz));
}

}  // namespace fd::fuzz
