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
    // A regular file is read at once into a buffer of its size (baked rigs are tens of MB);
    // anything else (a pipe) is streamed.
    if (std::filesystem::is_regular_file(path, ec)) {
        std::string bytes(static_cast<size_t>(std::filesystem::file_size(path, ec)), '\0');
        if (!ec && in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())) && in.peek() == std::char_traits<char>::eof()) return bytes;
        if (in.bad()) return makeError(ErrorCode::IoError, path + ": read failed");
        in.clear();
        in.seekg(0);
    }
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (in.bad()) return makeError(ErrorCode::IoError, path + ": read failed");
    return bytes.str();
}

}  // namespace fd
