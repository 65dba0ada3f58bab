#include <facedrive/preview/preview_image.h>

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <facedrive/core/atomic_file.h>
#include <facedrive/core/quoted_text.h>

namespace fd::preview {
namespace {

/// 5 x 7 glyphs, one byte per row, top row first, bit 4 the leftmost pixel.
struct Glyph {
    char c;
    uint8_t rows[7];
};
constexpr Glyph kFont[] = {
    {' ', {0, 0, 0, 0, 0, 0, 0}},
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},
    {'D', {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
    {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},
    {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},
    {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},
    {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}},
    {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},
    {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}},
    {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'Y', {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}},
    {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
    {'.', {0, 0, 0, 0, 0, 0x0C, 0x0C}},
    {',', {0, 0, 0, 0, 0x0C, 0x04, 0x08}},
    {'-', {0, 0, 0, 0x1F, 0, 0, 0}},
    {'_', {0, 0, 0, 0, 0, 0, 0x1F}},
    {':', {0, 0x0C, 0x0C, 0, 0x0C, 0x0C, 0}},
    {'/', {0, 0x01, 0x02, 0x04, 0x08, 0x10, 0}},
    {'%', {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}},
    {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},
    {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
    {'+', {0, 0x04, 0x04, 0x1F, 0x04, 0x04, 0}},
    {'=', {0, 0, 0x1F, 0, 0x1F, 0, 0}},
    {'?', {0x0E, 0x11, 0x01, 0x02, 0x04, 0, 0x04}},
};

const Glyph& glyphOf(char c) {
    const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (const Glyph& g : kFont)
        if (g.c == upper) return g;
    return kFont[std::size(kFont) - 1];
}

void setPixel(RgbaImage& image, int x, int y, const Rgb& color) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    uint8_t* p = &image.pixels[4 * (static_cast<size_t>(y) * image.width + x)];
    for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>(std::lround(255 * std::clamp(color[c], 0.0f, 1.0f)));
    p[3] = 255;
}

constexpr int kLabelHeight = 24;

}  // namespace

RgbaImage blankImage(int width, int height, const Rgb& color) {
    RgbaImage image;
    image.width = width, image.height = height;
    image.pixels.resize(4ull * width * height);
    fillRect(image, 0, 0, width, height, color);
    return image;
}

void fillRect(RgbaImage& image, int x, int y, int width, int height, const Rgb& color) {
    for (int j = std::max(0, y); j < std::min(image.height, y + height); ++j)
        for (int i = std::max(0, x); i < std::min(image.width, x + width); ++i) setPixel(image, i, j, color);
}

void fillDisc(RgbaImage& image, float cx, float cy, float radius, const Rgb& color) {
    for (int j = static_cast<int>(cy - radius) - 1; j <= static_cast<int>(cy + radius) + 1; ++j)
        for (int i = static_cast<int>(cx - radius) - 1; i <= static_cast<int>(cx + radius) + 1; ++i)
            if ((i + 0.5f - cx) * (i + 0.5f - cx) + (j + 0.5f - cy) * (j + 0.5f - cy) <= radius * radius) setPixel(image, i, j, color);
}

int textWidth(const std::string& text, int scale) { return static_cast<int>(text.size()) * 6 * scale; }

int drawText(RgbaImage& image, int x, int y, const std::string& text, const Rgb& color, int scale) {
    for (size_t k = 0; k < text.size(); ++k) {
        const Glyph& g = glyphOf(text[k]);
        for (int row = 0; row < 7; ++row)
            for (int col = 0; col < 5; ++col)
                if (g.rows[row] & (0x10 >> col)) fillRect(image, x + static_cast<int>(k) * 6 * scale + col * scale, y + row * scale, scale, scale, color);
    }
    return textWidth(text, scale);
}

void blit(RgbaImage& target, const RgbaImage& source, int x, int y) {
    for (int j = 0; j < source.height; ++j) {
        if (y + j < 0 || y + j >= target.height) continue;
        for (int i = 0; i < source.width; ++i) {
            if (x + i < 0 || x + i >= target.width) continue;
            std::copy_n(&source.pixels[4 * (static_cast<size_t>(j) * source.width + i)], 4,
                        &target.pixels[4 * (static_cast<size_t>(y + j) * target.width + x + i)]);
        }
    }
}

RgbaImage sideBySide(const std::vector<RgbaImage>& panels, const std::vector<std::string>& labels, const Rgb& background) {
    int width = 0, height = 0;
    for (const auto& p : panels) width += p.width, height = std::max(height, p.height);
    RgbaImage out = blankImage(width, height + kLabelHeight, background);
    int x = 0;
    for (size_t k = 0; k < panels.size(); ++k) {
        blit(out, panels[k], x, kLabelHeight);
        if (k < labels.size()) drawText(out, x + 8, 5, labels[k], Rgb(0.92f, 0.92f, 0.92f));
        x += panels[k].width;
    }
    return out;
}

RgbaImage grid(const std::vector<RgbaImage>& images, int columns, const Rgb& background) {
    int cellW = 0, cellH = 0;
    for (const auto& im : images) cellW = std::max(cellW, im.width), cellH = std::max(cellH, im.height);
    const int rows = (static_cast<int>(images.size()) + columns - 1) / columns;
    RgbaImage out = blankImage(cellW * std::min<int>(columns, static_cast<int>(images.size())), cellH * rows, background);
    for (size_t k = 0; k < images.size(); ++k) blit(out, images[k], static_cast<int>(k % columns) * cellW, static_cast<int>(k / columns) * cellH);
    return out;
}

Result<void> parsePictureSize(const std::string& text, const std::string& option, int& width, int& height) {
    if (std::sscanf(text.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16 || width > 8192 || height > 8192)
        return makeError(ErrorCode::InvalidInput, option + ": " + quote(text) + " is not WIDTHxHEIGHT (16 to 8192 each)");
    return {};
}

Result<void> writePng(const std::string& path, const RgbaImage& image) {
    auto file = AtomicFileWriter::open(path);
    if (!file) return file.error();
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        return makeError(ErrorCode::IoError, path + ": cannot start a PNG");
    }
    std::vector<uint8_t> rgb(3ull * image.width * image.height);
    for (size_t p = 0; p < rgb.size() / 3; ++p) std::copy_n(&image.pixels[4 * p], 3, &rgb[3 * p]);
    if (setjmp(png_jmpbuf(png))) {  // libpng reports its errors by longjmp
        png_destroy_write_struct(&png, &info);
        return makeError(ErrorCode::IoError, path + ": PNG encoding failed");
    }
    png_set_write_fn(
        png, &file->stream(),
        [](png_structp p, png_bytep data, png_size_t size) {
            static_cast<std::ostream*>(png_get_io_ptr(p))->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        },
        [](png_structp p) { static_cast<std::ostream*>(png_get_io_ptr(p))->flush(); });
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) png_write_row(png, &rgb[3ull * y * image.width]);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return file->commit();
}

}  // namespace fd::preview
