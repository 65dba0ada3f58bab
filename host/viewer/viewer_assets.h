#pragma once
/// \file viewer_assets.h
/// The files of the web viewer (`facedrive view`), embedded in the binary at build time.

#include <string_view>
#include <vector>

namespace fd::viewer {

struct Asset {
    const char* path;  ///< where it goes in the written folder, e.g. "three/three.module.min.js"
    const unsigned char* begin;
    const unsigned char* end;
    std::string_view bytes() const { return {reinterpret_cast<const char*>(begin), static_cast<size_t>(end - begin)}; }
};

/// Every file of the page except the .glb it shows.
const std::vector<Asset>& assets();

/// The version of the embedded three.js (its package.json).
const char* threeVersion();

}  // namespace fd::viewer
