// The live protocol's datagrams: what stream sends decodes back, and every kind of bad
// datagram is refused or skipped with a reason, never fatal.
#include <facedrive/live/osc_frames.h>
#include <facedrive/live/udp_socket.h>

#include <gtest/gtest.h>
#include <lo/lo.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace fd::live {
namespace {

LiveFrame sample() { return {41, {{"Nose", 1.5f, -2.f, 30.f}, {"LipUpper", 0.f, std::nanf(""), 2.f}}, 0}; }

std::vector<uint8_t> serialize(lo_bundle bundle) {
    size_t size = 0;
    void* bytes = lo_bundle_serialise(bundle, nullptr, &size);
    std::vector<uint8_t> out(static_cast<uint8_t*>(bytes), static_cast<uint8_t*>(bytes) + size);
    std::free(bytes);
    lo_bundle_free_recursive(bundle);
    return out;
}

TEST(OscFrames, WhatIsEncodedDecodesBack) {
    const std::vector<uint8_t> bytes = encodeFrame(sample());
    auto frame = decodeFrame(bytes.data(), bytes.size());
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_EQ(frame->number, 41);
    ASSERT_EQ(frame->markers.size(), 2u);
    EXPECT_EQ(frame->markers[0].label, "Nose");
    EXPECT_EQ(frame->markers[0].z, 30.f);
    EXPECT_TRUE(std::isnan(frame->markers[1].y));  // a lost marker stays lost
    EXPECT_EQ(frame->skippedMessages, 0);
}

TEST(OscFrames, BadDatagramsAreRefusedWithAReason) {
    const std::vector<uint8_t> good = encodeFrame(sample());
    const auto refused = [](const std::vector<uint8_t>& bytes, const std::string& reason) {
        auto frame = decodeFrame(bytes.data(), bytes.size());
        ASSERT_FALSE(frame.ok()) << reason;
        EXPECT_NE(frame.error().message.find(reason), std::string::npos) << frame.error().message;
        EXPECT_EQ(frame.error().message.rfind("malformed datagram: ", 0), 0u);
    };
    refused({}, "not an OSC bundle");
    refused(std::vector<uint8_t>(100, 0x41), "not an OSC bundle");
    for (size_t cut : {good.size() - 1, good.size() - 5, size_t(18)}) refused(std::vector<uint8_t>(good.begin(), good.begin() + cut), "");
    std::vector<uint8_t> lying = good;
    lying[16] = 0x7f;  // the first element says it is 2 GB long
    refused(lying, "bytes at byte 16");
    lying = good;
    lying[19] = 3;  // not a multiple of 4
    refused(lying, "an element of");
    // No frame message: only a marker.
    lo_bundle markersOnly = lo_bundle_new(LO_TT_IMMEDIATE);
    lo_message m = lo_message_new();
    lo_message_add_string(m, "Nose");
    lo_message_add_float(m, 1), lo_message_add_float(m, 2), lo_message_add_float(m, 3);
    lo_bundle_add_message(markersOnly, "/facedrive/marker", m);
    refused(serialize(markersOnly), "no /facedrive/frame message");
    // A bundle inside the bundle.
    lo_bundle outer = lo_bundle_new(LO_TT_IMMEDIATE), inner = lo_bundle_new(LO_TT_IMMEDIATE);
    lo_message n = lo_message_new();
    lo_message_add_int32(n, 3);
    lo_bundle_add_message(inner, "/facedrive/frame", n);
    lo_bundle_add_bundle(outer, inner);
    refused(serialize(outer), "nested bundle");
}

TEST(OscFrames, UnknownAddressesWrongTypeTagsAndHugeLabelsAreSkippedAndCounted) {
    lo_bundle bundle = lo_bundle_new(LO_TT_IMMEDIATE);
    lo_message number = lo_message_new();
    lo_message_add_int32(number, 7);
    lo_bundle_add_message(bundle, "/facedrive/frame", number);
    lo_message other = lo_message_new();
    lo_message_add_int32(other, 1);
    lo_bundle_add_message(bundle, "/avatar/parameters/Blink", other);  // unknown address
    lo_message doubles = lo_message_new();
    lo_message_add_string(doubles, "Nose");
    lo_message_add_double(doubles, 1), lo_message_add_double(doubles, 2), lo_message_add_double(doubles, 3);
    lo_bundle_add_message(bundle, "/facedrive/marker", doubles);  // sddd, not sfff
    lo_message huge = lo_message_new();
    const std::string label(10000, 'x');
    lo_message_add_string(huge, label.c_str());
    lo_message_add_float(huge, 1), lo_message_add_float(huge, 2), lo_message_add_float(huge, 3);
    lo_bundle_add_message(bundle, "/facedrive/marker", huge);
    lo_message good = lo_message_new();
    lo_message_add_string(good, "Chin");
    lo_message_add_float(good, 4), lo_message_add_float(good, 5), lo_message_add_float(good, 6);
    lo_bundle_add_message(bundle, "/facedrive/marker", good);
    const std::vector<uint8_t> bytes = serialize(bundle);
    auto frame = decodeFrame(bytes.data(), bytes.size());
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_EQ(frame->number, 7);
    EXPECT_EQ(frame->skippedMessages, 3);
    ASSERT_EQ(frame->markers.size(), 1u);
    EXPECT_EQ(frame->markers[0].label, "Chin");
}

TEST(UdpUrl, ParsesAndRefusesWithTheOption) {
    auto a = parseUdpUrl("udp://127.0.0.1:9000", "--listen");
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(a->host, "127.0.0.1");
    EXPECT_EQ(a->port, 9000);
    EXPECT_EQ(parseUdpUrl("udp://localhost:0", "--to")->host, "127.0.0.1");
    for (const char* bad : {"tcp://127.0.0.1:9000", "udp://127.0.0.1", "udp://127.0.0.1:70000", "udp://example.org:9000", "udp://1.2.3.4:x"}) {
        auto r = parseUdpUrl(bad, "--listen");
        ASSERT_FALSE(r.ok()) << bad;
        EXPECT_EQ(r.error().message.rfind("--listen: ", 0), 0u) << r.error().message;
    }
}

TEST(Udp, ADatagramCrossesTheLoopback) {
    auto receiver = UdpReceiver::bind({"127.0.0.1", 0});
    ASSERT_TRUE(receiver.ok()) << receiver.error().message;
    ASSERT_NE(receiver->boundAddress().port, 0);
    auto sender = UdpSender::connect(receiver->boundAddress());
    ASSERT_TRUE(sender.ok()) << sender.error().message;
    auto none = receiver->receive(0);  // nothing yet: no wait
    ASSERT_TRUE(none.ok());
    EXPECT_FALSE(none->has_value());
    const std::vector<uint8_t> bytes = encodeFrame(sample());
    ASSERT_TRUE(sender->send(bytes).ok());
    auto got = receiver->receive(2000);
    ASSERT_TRUE(got.ok() && got->has_value());
    EXPECT_EQ(std::vector<uint8_t>((*got)->begin(), (*got)->end()), bytes);
}

}  // namespace
}  // namespace fd::live
