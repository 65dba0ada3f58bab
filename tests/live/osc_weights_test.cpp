// What `live --send-weights` sends: decoded by liblo's own server (an independent reader
// of OSC bundles) from a real datagram on the loopback, every name and weight as encoded.
#include <facedrive/live/osc_weights.h>
#include <facedrive/live/udp_socket.h>

#include <gtest/gtest.h>
#include <lo/lo.h>

#include "live/osc_arguments.h"

#include <string>
#include <utility>
#include <vector>

namespace fd::live {
namespace {

using test::oscString;
using test::oscValue;

struct Received {
    std::vector<int> frames;
    std::vector<std::pair<std::string, float>> weights;
};

int onFrame(const char*, const char*, lo_arg** argv, int, lo_message, void* user) {
    static_cast<Received*>(user)->frames.push_back(oscValue<int32_t>(argv[0]));
    return 0;
}
int onWeight(const char*, const char*, lo_arg** argv, int, lo_message, void* user) {
    static_cast<Received*>(user)->weights.emplace_back(oscString(argv[0]), oscValue<float>(argv[1]));
    return 0;
}

TEST(OscWeights, LibloReadsEveryNameAndWeight) {
    lo_server server = lo_server_new_with_proto(nullptr, LO_UDP, nullptr);  // a free port
    ASSERT_NE(server, nullptr);
    Received received;
    lo_server_add_method(server, "/facedrive/frame", "i", onFrame, &received);
    lo_server_add_method(server, "/facedrive/weight", "sf", onWeight, &received);
    auto sender = UdpSender::connect({"127.0.0.1", static_cast<uint16_t>(lo_server_get_port(server))});
    ASSERT_TRUE(sender.ok()) << sender.error().message;

    // Names of every length modulo 4 (OSC pads strings to words).
    const std::vector<std::string> names = {"jawOpen", "eyeBlink_L", "eyeBlink_R", "a", "ab", "abc", "abcd"};
    auto encoder = WeightsEncoder::create(names);
    ASSERT_TRUE(encoder.ok()) << encoder.error().message;
    for (int frame : {7, -3}) {
        const std::vector<float> weights = {0.f, 1.f, 0.25f, 0.5f, 0.125f, 1e-7f, static_cast<float>(frame) / 10};
        ASSERT_TRUE(sender->send(encoder->encode(frame, weights)).ok());
        ASSERT_GT(lo_server_recv_noblock(server, 2000), 0) << "no datagram within 2 s";
        ASSERT_EQ(received.weights.size(), names.size());
        EXPECT_EQ(received.frames, std::vector<int>{frame});
        for (size_t k = 0; k < names.size(); ++k) {
            EXPECT_EQ(received.weights[k].first, names[k]);
            EXPECT_EQ(received.weights[k].second, weights[k]) << names[k];
        }
        received = {};
    }
    lo_server_free(server);
}

TEST(OscWeights, MoreShapesThanADatagramHoldsAreRefused) {
    const std::vector<std::string> names(2048, std::string(40, 's'));
    auto encoder = WeightsEncoder::create(names);
    ASSERT_FALSE(encoder.ok());
    EXPECT_NE(encoder.error().message.find("more than one datagram holds"), std::string::npos) << encoder.error().message;
    auto nul = WeightsEncoder::create({std::string("a\0b", 3)});
    ASSERT_FALSE(nul.ok());
}

}  // namespace
}  // namespace fd::live
