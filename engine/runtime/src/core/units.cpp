#include <facedrive/core/units.h>

namespace fd {

std::optional<double> metresPerUnit(const std::string& units) {
    if (units == "mm") return 0.001;
    if (units == "cm") return 0.01;
    if (units == "m") return 1.0;
    return std::nullopt;
}

}  // namespace fd
