#pragma once
/// \file osc_frames.h
/// facedrive's live protocol, OSC 1.0 over UDP (README "Live"): one bundle per capture
/// frame, holding `/facedrive/frame` (int32 frame number) and one `/facedrive/marker` per
/// marker (type tags `sfff`: label, x, y, z in the capture's units; NaN for a lost one).
/// Frames are encoded with liblo; received ones are parsed here, bounds-checked, without
/// allocating (liblo's decoder allocates each message), and tested against liblo's.

#include <cstdint>
#include <string>
#include <vector>

#include <facedrive/capture/marker_frame.h>
#include <facedrive/core/result.h>

namespace fd::live {

using LiveMarker = LabelledMarker;

/// One capture frame as sent or received.
struct LiveFrame : MarkerFrame {
    int skippedMessages = 0;  ///< received: messages of the bundle with an unknown address or type tags
};

/// Labels longer than this are skipped (counted), not kept.
constexpr size_t kMaxLabelBytes = 256;

/// The datagram of one frame (an OSC bundle, immediate time tag).
std::vector<uint8_t> encodeFrame(const LiveFrame& frame);

/// Decodes one datagram. An error (never fatal to a stream) says what is wrong without
/// echoing the bytes: not a bundle, element sizes that lie, a nested bundle, no frame
/// message or two. Messages with an unknown address or type tags, undecodable messages
/// and over-long labels are skipped and counted in `skippedMessages`.
Result<LiveFrame> decodeFrame(const uint8_t* data, size_t size);

/// decodeFrame into `frame`, reusing its markers: frame after frame with as many markers
/// and labels of up to 15 bytes (std::string's own storage), it allocates nothing. On an
/// error `frame` holds nothing of use.
Result<void> decodeFrame(const uint8_t* data, size_t size, LiveFrame& frame);

}  // namespace fd::live
