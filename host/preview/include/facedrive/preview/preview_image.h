#pragma once
/// \file preview_image.h
/// What the previews draw on the CPU after the GPU: labels (a built-in 5 x 7 pixel
/// font), colour bars, dots, panels laid side by side, and PNG files (libpng).

#include <string>
#include <vector>

#include <Eigen/Core>

#include <facedrive/core/result.h>
#include <facedrive/preview/preview_renderer.h>

namespace fd::preview {

using Rgb = Eigen::Vector3f;  ///< components in [0, 1]

/// A width x height image filled with `colour`.
RgbaImage blankImage(int width, int height, const Rgb& color);

void fillRect(RgbaImage& image, int x, int y, int width, int height, const Rgb& color);
void fillDisc(RgbaImage& image, float cx, float cy, float radius, const Rgb& color);

/// Draws `text` with its top-left corner at (x, y), each font pixel `scale` pixels wide;
/// letters are drawn as capitals, characters outside the font as '?'. Returns the width.
int drawText(RgbaImage& image, int x, int y, const std::string& text, const Rgb& color, int scale = 2);
int textWidth(const std::string& text, int scale = 2);

/// Copies `source` into `target` with its top-left corner at (x, y), clipped.
void blit(RgbaImage& target, const RgbaImage& source, int x, int y);

/// Panels side by side, each with its label above, on `background`.
RgbaImage sideBySide(const std::vector<RgbaImage>& panels, const std::vector<std::string>& labels, const Rgb& background);

/// Images in a grid of `columns`, in order, on `background`.
RgbaImage grid(const std::vector<RgbaImage>& images, int columns, const Rgb& background);

/// WIDTHxHEIGHT of a picture (16 to 8192 each), from `option`'s text.
Result<void> parsePictureSize(const std::string& text, const std::string& option, int& width, int& height);

/// Writes an 8-bit RGB PNG (temporary file, then rename: never half-written).
Result<void> writePng(const std::string& path, const RgbaImage& image);

}  // namespace fd::preview
