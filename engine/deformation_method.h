#pragma once
/// \file deformation_method.h
/// The per-vertex deformations facedrive evaluates.

#include <optional>
#include <string>
#include <string_view>

namespace fd {

/// hybrid: a * PBW + (1 - a) * RBF (paper eq. 11); pbw: local only (a = 1); rbf: global
/// multiquadric only (a = 0); grbf: the baseline, a geodesic RBF (Rhee et al. 2011).
enum class DeformationMethod { Hybrid, Pbw, Rbf, Grbf };

inline const char* methodName(DeformationMethod m) {
    switch (m) {
        case DeformationMethod::Hybrid: return "hybrid";
        case DeformationMethod::Pbw: return "pbw";
        case DeformationMethod::Rbf: return "rbf";
        case DeformationMethod::Grbf: return "grbf";
    }
    return "?";
}

inline std::optional<DeformationMethod> parseMethod(std::string_view name) {
    for (auto m : {DeformationMethod::Hybrid, DeformationMethod::Pbw, DeformationMethod::Rbf, DeformationMethod::Grbf})
        if (name == methodName(m)) return m;
    return std::nullopt;
}

}  // namespace fd
