#pragma once
/// \file preview_colors.h
/// What the previews colour and from where they look: the skin material, the heat map
/// of the overlays with its legend, a palette for the feature cells, and a camera framed
/// on the face from one of four views.

#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/preview/preview_image.h>
#include <facedrive/preview/preview_renderer.h>

namespace fd::preview {

inline const Rgb kSkin(0.86f, 0.70f, 0.60f);
inline const Rgb kPreviewBackground(0.16f, 0.17f, 0.19f);

/// The heat map at t in [0, 1]: dark blue (0, "nothing") through cyan, yellow, to red.
Rgb heatColor(float t);

/// A distinct colour for cell k (golden-angle hues).
Rgb cellColor(int k);

/// Per-vertex RGB of `values` on the heat map, 0 at the bottom and `top` at the top.
std::vector<float> heatColors(const std::vector<float>& values, float top);

/// Draws the heat map's legend on the right edge: a bar from 0 to `top` and its labels.
void drawLegend(RgbaImage& image, float top, const std::string& units);

/// "front", "three-quarter", "profile" or "back": the camera looking at the centre of
/// `bounds` (min and max corners) from that side, far enough that it fills the frame.
PreviewCamera framedCamera(const std::string& view, const Eigen::Vector3f& lower, const Eigen::Vector3f& upper, int width, int height);

}  // namespace fd::preview
