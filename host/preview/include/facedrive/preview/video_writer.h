#pragma once
/// \file video_writer.h
/// MP4 video through the ffmpeg program (Debian package ffmpeg), fed raw RGBA frames
/// on a pipe; the file appears only when every frame was encoded.

#include <cstdio>
#include <memory>
#include <string>

#include <facedrive/core/result.h>
#include <facedrive/preview/preview_renderer.h>

namespace fd::preview {

/// Fails with the message users need when ffmpeg is not on the PATH.
Result<void> ffmpegAvailable();

class VideoWriter {
public:
    static Result<std::unique_ptr<VideoWriter>> open(const std::string& path, int width, int height, double fps);
    /// Appends one frame of the size given to open().
    Result<void> write(const RgbaImage& frame);
    /// Waits for ffmpeg and renames the finished file into place.
    Result<void> finish();
    ~VideoWriter();

private:
    VideoWriter() = default;
    std::FILE* m_pipe = nullptr;
    std::string m_path, m_tempPath;
    int m_width = 0, m_height = 0;
};

}  // namespace fd::preview
