#include <facedrive/core/units.h>

#include <cmath>

namespace fd {

std::optional<double> metresPerUnit(const std::string& units) {
    if (units == "mm") return 0.001;
    if (units == "cm") return 0.01;
    if (units == "m") return 1.0;
    return std::nullopt;
}

std::optional<std::string> inferFaceUnits(double diagonal) {
    std::optional<std::string> best;
    double closest = 0.0;
    for (const char* units : {"mm", "cm", "m"}) {
        const double centimetres = diagonal * *metresPerUnit(units) * 100.0;
        if (!(centimetres >= 6.0 && centimetres <= 90.0)) continue;
        const double distance = std::abs(std::log(centimetres / 25.0));
        if (!best || distance < closest) best = units, closest = distance;
    }
    return best;
}

}  // namespace fd
