#include <facedrive/video/video_source.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavdevice/avdevice.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libswscale/swscale.h>
}

#include <facedrive/core/quoted_text.h>

namespace fd::video {
namespace {

std::string lowerExtension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

bool isImagePath(const std::string& path) {
    const std::string e = lowerExtension(path);
    return e == ".png" || e == ".jpg" || e == ".jpeg";
}

std::string avText(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

Error videoError(const std::string& path, const std::string& problem) { return makeError(ErrorCode::InvalidInput, quote(path) + ": " + problem); }

/// One file through FFmpeg: its best video stream decoded and converted to RGB8.
class Decoder {
public:
    static Result<std::unique_ptr<Decoder>> open(const std::string& path) {
        av_log_set_level(AV_LOG_QUIET);  // FFmpeg's own messages may quote the file's bytes: ours say what went wrong
        std::unique_ptr<Decoder> d(new Decoder(path));
        const AVInputFormat* camera = nullptr;  // a V4L2 device, through libavdevice
        if (isCameraPath(path)) {
            avdevice_register_all();
            camera = av_find_input_format("video4linux2");
            if (!camera) return videoError(path, "this FFmpeg has no V4L2 input");
        }
        if (int r = avformat_open_input(&d->m_format, path.c_str(), camera, nullptr); r < 0)
            return videoError(path, camera ? "the camera cannot be opened (" + avText(r) + ")" : "not a video FFmpeg can open (" + avText(r) + ")");
        if (int r = avformat_find_stream_info(d->m_format, nullptr); r < 0) return videoError(path, "its streams cannot be read (" + avText(r) + ")");
        const AVCodec* codec = nullptr;
        d->m_stream = av_find_best_stream(d->m_format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
        if (d->m_stream < 0 || !codec) return videoError(path, d->m_stream == AVERROR_DECODER_NOT_FOUND ? "no decoder for its video codec" : "no video stream");
        const AVStream* stream = d->m_format->streams[d->m_stream];
        const AVCodecParameters* par = stream->codecpar;
        if (par->width <= 0 || par->height <= 0 || par->width > kMaxFrameSide || par->height > kMaxFrameSide)
            return videoError(path, "frame size " + std::to_string(par->width) + "x" + std::to_string(par->height) + " is out of range (1 to " +
                                        std::to_string(kMaxFrameSide) + " pixels a side)");
        d->m_codec = avcodec_alloc_context3(codec);
        d->m_packet = av_packet_alloc();
        d->m_frame = av_frame_alloc();
        if (!d->m_codec || !d->m_packet || !d->m_frame) return makeError(ErrorCode::IoError, quote(path) + ": out of memory for the decoder");
        if (int r = avcodec_parameters_to_context(d->m_codec, par); r < 0) return videoError(path, "its codec parameters are invalid (" + avText(r) + ")");
        d->m_codec->thread_count = 1;  // the tracker runs beside it on the other core
        if (int r = avcodec_open2(d->m_codec, codec, nullptr); r < 0) return videoError(path, "its decoder cannot open (" + avText(r) + ")");
        d->m_width = par->width, d->m_height = par->height;
        d->m_timeBase = av_q2d(stream->time_base);
        const AVRational rate = stream->avg_frame_rate.num > 0 ? stream->avg_frame_rate : stream->r_frame_rate;
        d->m_rateHz = rate.num > 0 && rate.den > 0 ? av_q2d(rate) : 0.0;
        d->m_frames = stream->nb_frames;
        d->m_codecName = codec->name;
        if (d->m_format->duration > 0) d->m_seconds = d->m_format->duration / double(AV_TIME_BASE);
        return d;
    }

    ~Decoder() {
        sws_freeContext(m_sws);
        av_frame_free(&m_frame);
        av_packet_free(&m_packet);
        avcodec_free_context(&m_codec);
        avformat_close_input(&m_format);
    }

    /// The next decoded frame as RGB8 (time: the stream's, seconds); false at the end.
    Result<bool> next(VideoFrame& out, int& corrupt) {
        for (;;) {
            const int received = avcodec_receive_frame(m_codec, m_frame);
            if (received == 0) return m_failures = 0, convert(out);
            if (received == AVERROR_EOF) return false;
            if (received != AVERROR(EAGAIN)) {  // a frame the decoder gave up on: skipped like a corrupt packet, the next packet read
                ++corrupt;
                if (++m_failures > kMaxFailures) return videoError(m_path, "its decoder fails on frame after frame (" + avText(received) + ")");
            } else {
                m_failures = 0;
            }
            if (m_draining) return false;
            const int read = av_read_frame(m_format, m_packet);
            if (read < 0) {  // the end, or a container cut short or broken: what was decoded stands
                if (read != AVERROR_EOF) ++corrupt;
                avcodec_send_packet(m_codec, nullptr);
                m_draining = true;
                continue;
            }
            if (m_packet->stream_index == m_stream && avcodec_send_packet(m_codec, m_packet) < 0) ++corrupt;
            av_packet_unref(m_packet);
        }
    }

    int width() const { return m_width; }
    int height() const { return m_height; }
    double rateHz() const { return m_rateHz; }
    long frames() const { return m_frames; }
    double seconds() const { return m_seconds; }
    const std::string& codecName() const { return m_codecName; }

private:
    explicit Decoder(std::string path) : m_path(std::move(path)) {}

    Result<bool> convert(VideoFrame& out) {
        const int w = m_frame->width, h = m_frame->height;
        if (w != m_width || h != m_height)
            return videoError(m_path, "the frame size changes from " + std::to_string(m_width) + "x" + std::to_string(m_height) + " to " + std::to_string(w) +
                                          "x" + std::to_string(h) + " mid-stream");
        m_sws = sws_getCachedContext(m_sws, w, h, static_cast<AVPixelFormat>(m_frame->format), w, h, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
        if (!m_sws) return videoError(m_path, "its pixel format cannot be converted to RGB");
        out.width = w, out.height = h;
        out.rgb.resize(static_cast<size_t>(w) * h * 3);
        uint8_t* planes[1] = {out.rgb.data()};
        const int strides[1] = {3 * w};
        sws_scale(m_sws, m_frame->data, m_frame->linesize, 0, h, planes, strides);
        const int64_t pts = m_frame->best_effort_timestamp;
        out.time = pts == AV_NOPTS_VALUE ? std::nan("") : pts * m_timeBase;
        av_frame_unref(m_frame);
        return true;
    }

    std::string m_path;
    AVFormatContext* m_format = nullptr;
    AVCodecContext* m_codec = nullptr;
    AVPacket* m_packet = nullptr;
    AVFrame* m_frame = nullptr;
    SwsContext* m_sws = nullptr;
    int m_stream = -1, m_width = 0, m_height = 0;
    double m_timeBase = 0.0, m_rateHz = 0.0, m_seconds = 0.0;
    long m_frames = 0;
    std::string m_codecName;
    bool m_draining = false;
    int m_failures = 0;  // decoding errors in a row
    static constexpr int kMaxFailures = 1000;
};

/// A video file: times from its timestamps, counted from the first frame's; a frame
/// without one (or with one out of order) a frame period after the one before.
class FileSource final : public VideoSource {
public:
    explicit FileSource(std::unique_ptr<Decoder> decoder) : m_decoder(std::move(decoder)) {
        m_width = m_decoder->width(), m_height = m_decoder->height(), m_rateHz = m_decoder->rateHz(), m_frameHint = m_decoder->frames();
        char text[160];
        std::snprintf(text, sizeof text, "%s %dx%d, %.4g fps, %.3g s", m_decoder->codecName().c_str(), m_width, m_height, m_rateHz, m_decoder->seconds());
        m_description = text;
        if (m_frameHint <= 0 && m_rateHz > 0) m_frameHint = std::lround(m_decoder->seconds() * m_rateHz);
    }
    Result<bool> next(VideoFrame& frame) override {
        auto got = m_decoder->next(frame, m_corrupt);
        if (!got || !*got) return got;
        const double period = m_rateHz > 0 ? 1.0 / m_rateHz : 1.0 / 30.0;
        if (m_index == 0) m_start = std::isnan(frame.time) ? 0.0 : frame.time;
        double t = std::isnan(frame.time) ? m_last + period : frame.time - m_start;
        if (m_index > 0 && !(t > m_last)) t = m_last + period;
        frame.time = m_last = t;
        frame.index = m_index++;
        return true;
    }

private:
    std::unique_ptr<Decoder> m_decoder;
    int m_index = 0;
    double m_start = 0.0, m_last = 0.0;
};

/// A folder of images in name order, each decoded by FFmpeg, at a fixed rate.
class FolderSource final : public VideoSource {
public:
    FolderSource(std::vector<std::string> files, double rateHz) : m_files(std::move(files)) {
        m_rateHz = rateHz;
        m_frameHint = static_cast<long>(m_files.size());
        m_description = "folder of " + std::to_string(m_files.size()) + " images, " + std::to_string(rateHz).substr(0, 5) + " fps";
    }
    Result<void> start() {
        auto first = Decoder::open(m_files.front());
        if (!first) return first.error();
        m_width = (*first)->width(), m_height = (*first)->height();
        return {};
    }
    Result<bool> next(VideoFrame& frame) override {
        if (m_index >= static_cast<int>(m_files.size())) return false;
        const std::string& file = m_files[static_cast<size_t>(m_index)];
        auto image = readImage(file);
        if (!image) return image.error();
        if (image->width != m_width || image->height != m_height)
            return videoError(file, "its size differs from the folder's first image (" + std::to_string(m_width) + "x" + std::to_string(m_height) + ")");
        frame = std::move(*image);
        frame.time = m_index / m_rateHz;
        frame.index = m_index++;
        return true;
    }

private:
    std::vector<std::string> m_files;
    int m_index = 0;
};

}  // namespace

bool isCameraPath(const std::string& path) { return path.rfind("/dev/video", 0) == 0; }

bool isVideoPath(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        for (const auto& entry : std::filesystem::directory_iterator(path, ec))
            if (isImagePath(entry.path().string())) return true;
        return false;
    }
    const std::string e = lowerExtension(path);
    for (const char* known : {".mp4", ".mov", ".mkv", ".webm", ".avi", ".m4v", ".y4m", ".mpg", ".mpeg", ".ts"})
        if (e == known) return true;
    return false;
}

Result<std::unique_ptr<VideoSource>> VideoSource::open(const std::string& path, double folderRateHz) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        std::vector<std::string> files;
        for (const auto& entry : std::filesystem::directory_iterator(path, ec))
            if (entry.is_regular_file() && isImagePath(entry.path().string())) files.push_back(entry.path().string());
        if (ec) return makeError(ErrorCode::IoError, quote(path) + ": the folder cannot be listed (" + ec.message() + ")");
        if (files.empty()) return videoError(path, "a folder of frames, but it holds no PNG or JPEG image");
        std::sort(files.begin(), files.end());
        auto source = std::make_unique<FolderSource>(std::move(files), folderRateHz > 0 ? folderRateHz : 30.0);
        if (auto started = source->start(); !started) return started.error();
        return std::unique_ptr<VideoSource>(std::move(source));
    }
    if (!std::filesystem::exists(path, ec)) return makeError(ErrorCode::IoError, quote(path) + ": no such file");
    auto decoder = Decoder::open(path);
    if (!decoder) return decoder.error();
    return std::unique_ptr<VideoSource>(std::make_unique<FileSource>(std::move(*decoder)));
}

Result<VideoFrame> readImage(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return makeError(ErrorCode::IoError, quote(path) + ": no such file");
    auto decoder = Decoder::open(path);
    if (!decoder) return decoder.error();
    VideoFrame frame;
    int corrupt = 0;
    auto got = (*decoder)->next(frame, corrupt);
    if (!got) return got.error();
    if (!*got) return videoError(path, "the image cannot be decoded");
    return frame;
}

}  // namespace fd::video
