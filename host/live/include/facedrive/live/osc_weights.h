#pragma once
/// \file osc_weights.h
/// What `live --send-weights` sends after each applied frame, for a renderer that drives
/// its own morph targets (README "Live"): one OSC 1.0 bundle (immediate time tag) holding
/// `/facedrive/frame` (int32, the frame number received) and one `/facedrive/weight` per
/// blendshape (type tags `sf`: the shape's name, its weight in [0, 1]), in the basis'
/// order. The datagram is written into a buffer made once: encoding allocates nothing.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <facedrive/core/result.h>

namespace fd::live {

class WeightsEncoder {
public:
    /// The shapes' names, as the rig's basis gives them. An error when the bundle would
    /// not fit one UDP datagram.
    static Result<WeightsEncoder> create(const std::vector<std::string>& names);

    /// The datagram of one frame's weights (as many as names); valid until the next call.
    std::span<const uint8_t> encode(int32_t frameNumber, std::span<const float> weights);

private:
    WeightsEncoder() = default;
    std::vector<uint8_t> m_datagram;  // every byte but the frame number's and the weights'
    std::vector<size_t> m_weightOffsets;
};

}  // namespace fd::live
