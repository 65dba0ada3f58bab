#include <facedrive/capture/mocap_reader.h>

#include <algorithm>
#include <filesystem>

#include <facedrive/capture/mocap_c3d.h>
#include <facedrive/capture/mocap_csv.h>
#include <facedrive/capture/mocap_trc.h>
#include <facedrive/core/atomic_file.h>
#include <facedrive/core/quoted_text.h>

namespace fd {
namespace {

std::string extensionOf(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace

Result<MarkerSet> readMocap(const std::string& path) {
    const std::string ext = extensionOf(path);
    if (ext == ".c3d") return readC3d(path);
    if (ext == ".trc") return readTrc(path);
    if (ext == ".csv") return readMocapCsv(path);
    return makeError(ErrorCode::InvalidInput, path + ": unknown capture format " + quote(ext) + " (supported: .c3d, .trc, .csv)");
}

Result<void> writeMocap(const MarkerSet& markers, const std::string& path) {
    const std::string ext = extensionOf(path);
    if (ext == ".csv") return writeFileAtomically(path, formatMocapCsv(markers));
    if (ext == ".trc") return writeFileAtomically(path, formatTrc(markers, std::filesystem::path(path).filename().string()));
    return makeError(ErrorCode::InvalidInput, path + ": can write captures as .csv or .trc, not " + quote(ext) + "");
}

}  // namespace fd
