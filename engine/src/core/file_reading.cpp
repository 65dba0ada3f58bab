#include <facedrive/core/file_reading.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fd {

Result<std::string> readWholeFile(const std::string& path, const std::string& what) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return makeError(ErrorCode::IoError, path + ": is a directory, not " + what);
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError(ErrorCode::IoError, path + ": cannot open for reading");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (in.bad()) return makeError(ErrorCode::IoError, path + ": read failed");
    return bytes.str();
}

}  // namespace fd
