#pragma once
/// \file video_source.h
/// Frames of a video, decoded by FFmpeg's libraries (libavformat, libavcodec, libswscale):
/// a file in any container and codec FFmpeg reads, or a folder of PNG/JPEG images (in
/// name order, at a rate given or 30 Hz). Frames come as RGB8 with their times in seconds
/// from the video's start, at every frame rate the video has (variable rates included).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <facedrive/core/result.h>

namespace fd::video {

/// The largest frame accepted (pixels a side): a header claiming more is refused before
/// anything is allocated.
inline constexpr int kMaxFrameSide = 8192;

/// Row-major RGB8 pixels, top row first.
struct VideoFrame {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
    double time = 0.0;  ///< seconds from the first frame
    int index = 0;      ///< 0-based, in decoding order
};

/// Whether `path` names a video facedrive reads (a folder with PNG or JPEG images in it, or
/// a file whose extension is a video container's: .mp4 .mov .mkv .webm .avi .m4v .y4m .mpg .mpeg .ts), for telling videos
/// from marker captures.
bool isVideoPath(const std::string& path);

/// Whether `path` names a V4L2 camera (/dev/videoN), which VideoSource::open reads live.
bool isCameraPath(const std::string& path);

class VideoSource {
public:
    /// Opens `path`: fails naming it when it is no video (or an empty folder), has no video
    /// stream, a codec FFmpeg lacks, or frames over kMaxFrameSide. `folderRateHz`: a
    /// folder's frame rate (0: 30).
    static Result<std::unique_ptr<VideoSource>> open(const std::string& path, double folderRateHz = 0.0);
    virtual ~VideoSource() = default;

    /// The next frame into `frame` (its buffer reused); false at the end. A corrupt packet
    /// is skipped and counted (corruptPackets); fails when the stream cannot be read on.
    virtual Result<bool> next(VideoFrame& frame) = 0;

    int width() const { return m_width; }
    int height() const { return m_height; }
    /// The average frame rate the file declares (0 when it does not say).
    double rateHz() const { return m_rateHz; }
    /// Frames the file says it has (0: unknown); for progress bars, not a promise.
    long frameCountHint() const { return m_frameHint; }
    /// "h264 640x480 30 fps, 10.0 s" or "folder of 120 images".
    const std::string& description() const { return m_description; }
    int corruptPackets() const { return m_corrupt; }

protected:
    int m_width = 0, m_height = 0;
    double m_rateHz = 0.0;
    long m_frameHint = 0;
    std::string m_description;
    int m_corrupt = 0;
};

/// One image (PNG, JPEG, anything FFmpeg decodes) as RGB8: a colour map, a frame.
Result<VideoFrame> readImage(const std::string& path);

}  // namespace fd::video
