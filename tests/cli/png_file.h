#pragma once
// PNG files the command-line tests read back (libpng's simplified API).
#include <cstdint>
#include <string>
#include <vector>

namespace fd::test {

struct Png {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
    const uint8_t* at(int x, int y) const { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
};

/// The image as 8-bit RGB; empty (0 x 0) when it cannot be read.
Png readPng(const std::string& path);

}  // namespace fd::test
