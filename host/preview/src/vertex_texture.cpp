#include <facedrive/preview/vertex_texture.h>

#include <cmath>

namespace fd::preview {

std::vector<float> textureColors(const Eigen::MatrixX2d& uvs, const std::vector<uint8_t>& rgb, int width, int height, const Eigen::Vector3f& fallback) {
    std::vector<float> colors(static_cast<size_t>(3 * uvs.rows()));
    const auto texel = [&](long x, long y, int c) {
        x = ((x % width) + width) % width, y = ((y % height) + height) % height;
        return rgb[3 * (static_cast<size_t>(y) * width + static_cast<size_t>(x)) + c] / 255.0f;
    };
    for (Eigen::Index v = 0; v < uvs.rows(); ++v) {
        float* out = &colors[3 * static_cast<size_t>(v)];
        if (!std::isfinite(uvs(v, 0)) || !std::isfinite(uvs(v, 1)) || width <= 0 || height <= 0) {
            out[0] = fallback.x(), out[1] = fallback.y(), out[2] = fallback.z();
            continue;
        }
        const double x = uvs(v, 0) * width - 0.5, y = uvs(v, 1) * height - 0.5;  // texel centres at half-integers
        const long x0 = static_cast<long>(std::floor(x)), y0 = static_cast<long>(std::floor(y));
        const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
        for (int c = 0; c < 3; ++c)
            out[c] =
                (1 - fy) * ((1 - fx) * texel(x0, y0, c) + fx * texel(x0 + 1, y0, c)) + fy * ((1 - fx) * texel(x0, y0 + 1, c) + fx * texel(x0 + 1, y0 + 1, c));
    }
    return colors;
}

}  // namespace fd::preview
