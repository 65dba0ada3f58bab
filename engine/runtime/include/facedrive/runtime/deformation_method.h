#pragma once
/// \file deformation_method.h
/// The per-vertex deformations facedrive evaluates.

#include <optional>
#include <string>
#include <string_view>

namespace fd {

/// hybrid: a * PBW + (1 - a) * RBF (paper eq. 11); pbw: local only (a = 1); rbf: global
/// multiquadric only (a = 0); grbf: the baseline, a geodesic RBF (Rhee et al. 2011);
/// biharmonic: screened biharmonic interpolation over the surface, beyond the paper
/// (facedrive/precompute/biharmonic_weights.h, docs/FIDELITY.md); blendshapes: the face's
/// own expressions solved to the markers, what they leave at the features interpolated
/// biharmonically (docs/BLENDSHAPES.md); blendshapes-only: the expressions alone.
enum class DeformationMethod { Hybrid, Pbw, Rbf, Grbf, Biharmonic, Blendshapes, BlendshapesOnly };

inline constexpr DeformationMethod kAllMethods[] = {DeformationMethod::Hybrid,         DeformationMethod::Pbw,        DeformationMethod::Rbf,
                                                    DeformationMethod::Grbf,           DeformationMethod::Biharmonic, DeformationMethod::Blendshapes,
                                                    DeformationMethod::BlendshapesOnly};

/// Whether `method` reads a blendshape basis.
inline constexpr bool usesBlendshapes(DeformationMethod m) { return m == DeformationMethod::Blendshapes || m == DeformationMethod::BlendshapesOnly; }

/// What `animate` and `demo` use unless told otherwise: the best measured on dense truth
/// (docs/FIDELITY.md: 0.24 unexplained motion against the paper's hybrid at 0.33, and ahead
/// on every feature subset tried). The paper's method stays available as `hybrid`.
inline constexpr DeformationMethod kDefaultMethod = DeformationMethod::Biharmonic;

inline const char* methodName(DeformationMethod m) {
    switch (m) {
        case DeformationMethod::Hybrid: return "hybrid";
        case DeformationMethod::Pbw: return "pbw";
        case DeformationMethod::Rbf: return "rbf";
        case DeformationMethod::Grbf: return "grbf";
        case DeformationMethod::Biharmonic: return "biharmonic";
        case DeformationMethod::Blendshapes: return "blendshapes";
        case DeformationMethod::BlendshapesOnly: return "blendshapes-only";
    }
    return "?";
}

inline std::optional<DeformationMethod> parseMethod(std::string_view name) {
    for (DeformationMethod m : kAllMethods)
        if (name == methodName(m)) return m;
    return std::nullopt;
}

}  // namespace fd
