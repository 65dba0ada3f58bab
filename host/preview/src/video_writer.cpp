#include <facedrive/preview/video_writer.h>

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace fd::preview {
namespace {

/// `text` as one word for /bin/sh.
std::string shellQuoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace

Result<void> ffmpegAvailable() {
    if (std::system("command -v ffmpeg > /dev/null 2>&1") == 0) return {};
    return makeError(ErrorCode::Unsupported, "--video needs the ffmpeg program, which is not installed (Debian: apt-get install ffmpeg)");
}

Result<std::unique_ptr<VideoWriter>> VideoWriter::open(const std::string& path, int width, int height, double fps) {
    std::unique_ptr<VideoWriter> w(new VideoWriter());
    w->m_path = path;
    w->m_tempPath = path + ".tmp-" + std::to_string(::getpid());
    w->m_width = width, w->m_height = height;
    std::ostringstream command;
    // yuv420p (what players expect) needs even sizes: pad by a pixel where odd.
    command << "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgba -s " << width << "x" << height << " -r " << fps << " -i - -vf "
            << shellQuoted("pad=ceil(iw/2)*2:ceil(ih/2)*2") << " -pix_fmt yuv420p -f mp4 " << shellQuoted(w->m_tempPath);
    std::signal(SIGPIPE, SIG_IGN);  // an ffmpeg that dies makes write() fail with a message, not kill us
    w->m_pipe = ::popen(command.str().c_str(), "w");
    if (!w->m_pipe) return makeError(ErrorCode::IoError, path + ": cannot start ffmpeg");
    return w;
}

Result<void> VideoWriter::write(const RgbaImage& frame) {
    if (frame.width != m_width || frame.height != m_height) return makeError(ErrorCode::InvalidInput, m_path + ": frames of different sizes");
    if (std::fwrite(frame.pixels.data(), 1, frame.pixels.size(), m_pipe) != frame.pixels.size())
        return makeError(ErrorCode::IoError, m_path + ": ffmpeg stopped reading frames");
    return {};
}

Result<void> VideoWriter::finish() {
    const int status = ::pclose(m_pipe);
    m_pipe = nullptr;
    std::error_code ec;
    if (status != 0) {
        std::filesystem::remove(m_tempPath, ec);
        return makeError(ErrorCode::IoError, m_path + ": ffmpeg failed (exit status " + std::to_string(status) + ")");
    }
    std::filesystem::rename(m_tempPath, m_path, ec);
    if (ec) return makeError(ErrorCode::IoError, m_path + ": cannot rename the finished video into place: " + ec.message());
    return {};
}

VideoWriter::~VideoWriter() {
    if (!m_pipe) return;
    ::pclose(m_pipe);  // an unfinished video: no file
    std::error_code ec;
    std::filesystem::remove(m_tempPath, ec);
}

}  // namespace fd::preview
