#include <facedrive/preview/preview_colors.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace fd::preview {

Rgb heatColor(float t) {
    static const Rgb stops[] = {{0.16f, 0.24f, 0.62f}, {0.13f, 0.62f, 0.80f}, {0.40f, 0.80f, 0.40f}, {0.96f, 0.84f, 0.22f}, {0.86f, 0.18f, 0.14f}};
    const float x = std::clamp(std::isfinite(t) ? t : 1.0f, 0.0f, 1.0f) * 4.0f;
    const int k = std::min(3, static_cast<int>(x));
    return stops[k] + (x - k) * (stops[k + 1] - stops[k]);
}

Rgb cellColor(int k) {
    const float hue = std::fmod(k * 0.618034f, 1.0f) * 6.0f;  // HSV with s = 0.55, v = 0.9
    const float s = 0.55f, v = 0.9f, f = hue - std::floor(hue);
    const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    switch (static_cast<int>(hue)) {
        case 0: return {v, t, p};
        case 1: return {q, v, p};
        case 2: return {p, v, t};
        case 3: return {p, q, v};
        case 4: return {t, p, v};
        default: return {v, p, q};
    }
}

std::vector<float> heatColors(const std::vector<float>& values, float top) {
    std::vector<float> out;
    out.reserve(3 * values.size());
    for (float v : values) {
        const Rgb c = heatColor(top > 0 ? v / top : 0.0f);
        out.insert(out.end(), {c.x(), c.y(), c.z()});
    }
    return out;
}

void drawLegend(RgbaImage& image, float top, const std::string& units) {
    const int barHeight = image.height * 3 / 5, x = image.width - 34, y = (image.height - barHeight) / 2;
    for (int j = 0; j < barHeight; ++j) fillRect(image, x, y + j, 14, 1, heatColor(1.0f - j / float(barHeight - 1)));
    char label[32];
    std::snprintf(label, sizeof label, "%.3g %s", top, units.c_str());
    const Rgb ink(0.92f, 0.92f, 0.92f);
    drawText(image, std::max(0, x + 14 - textWidth(label)), y - 20, label, ink);
    drawText(image, x, y + barHeight + 6, "0", ink);
}

PreviewCamera framedCamera(const std::string& view, const Eigen::Vector3f& lower, const Eigen::Vector3f& upper, int width, int height) {
    const Eigen::Vector3f center = 0.5f * (lower + upper);
    const float radius = 0.5f * (upper - lower).norm();
    const float degrees = view == "three-quarter" ? 35.0f : view == "profile" ? 90.0f : view == "back" ? 180.0f : 0.0f;
    const float a = degrees * std::numbers::pi_v<float> / 180.0f;
    const Eigen::Vector3f direction(std::sin(a), 0.0f, std::cos(a));  // +Z is out of the face, +X the subject's left
    const float fovY = 0.5f, aspect = width / float(height);
    const float fit = std::min(fovY, 2 * std::atan(std::tan(fovY / 2) * aspect));  // the narrower of the two angles
    const float distance = radius / std::sin(fit / 2) * 0.9f;                      // the bounding sphere is loose: the face fills the frame
    return lookAt(center + distance * direction, center, fovY, aspect, 0.05f * distance, distance + 3 * radius);
}

}  // namespace fd::preview
