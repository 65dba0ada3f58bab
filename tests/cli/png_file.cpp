#include "cli/png_file.h"

#include <png.h>

namespace fd::test {

Png readPng(const std::string& path) {
    Png out;
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str())) return out;
    image.format = PNG_FORMAT_RGB;
    out.rgb.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) return Png{};
    out.width = static_cast<int>(image.width), out.height = static_cast<int>(image.height);
    return out;
}

}  // namespace fd::test
