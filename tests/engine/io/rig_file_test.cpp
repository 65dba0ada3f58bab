// Rig JSON parsing.
#include <facedrive/io/rig_file.h>

#include <gtest/gtest.h>

namespace fd {
namespace {

TEST(RigFile, ParsesTheDesignLayoutInFileOrder) {
    auto rig = parseRigFile(R"({"mesh": "face.obj", "units": "mm", "features": {"Zed": 4, "Alpha": 1},
                                "stabilize": ["Zed"], "alpha": 0.25})",
                            "/data/rigs/r.json");
    ASSERT_TRUE(rig.ok()) << rig.error().message;
    EXPECT_EQ(rig->meshPath, "/data/rigs/face.obj");
    EXPECT_EQ(rig->units, "mm");
    ASSERT_EQ(rig->features.size(), 2u);
    EXPECT_EQ(rig->features[0].name, "Zed");
    EXPECT_EQ(rig->features[0].vertex, 4);
    EXPECT_EQ(rig->stabilize[0], "Zed");
    EXPECT_DOUBLE_EQ(*rig->alpha, 0.25);
}

TEST(RigFile, RoundTrips) {
    RigFile rig;
    rig.features = {{"A", 3}, {"B", 9}};
    rig.stabilize = {"B"};
    rig.alpha = 0.5;
    auto back = parseRigFile(formatRigFile(rig, "m.obj"), "x/r.json");
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->meshPath, "x/m.obj");
    EXPECT_EQ(back->features[1].vertex, 9);
}

TEST(RigFile, ErrorsNameTheProblem) {
    const std::pair<const char*, const char*> cases[] = {
        {"{\n\"mesh\": \"a.obj\",\n\"features\": {\"A\": 1,}\n}", "r.json:3: invalid JSON"},
        {"[]", "top level must be a JSON object"},
        {R"({"features": {"A": 1}})", "\"mesh\" must be a string"},
        {R"({"mesh": "a.obj", "features": {}})", "\"features\" must be a non-empty object"},
        {R"({"mesh": "a.obj", "features": {"A": -2}})", "feature 'A': vertex index must be a non-negative integer (0-based), got -2"},
        {R"({"mesh": "a.obj", "features": {"A": 1.5}})", "feature 'A': vertex index must be a non-negative integer"},
        {R"({"mesh": "a.obj", "features": {"A": "7"}})", "feature 'A': vertex index must be a non-negative integer"},
        {R"({"mesh": "a.obj", "units": "inch", "features": {"A": 1}})", "\"units\" must be"},
        {R"({"mesh": "a.obj", "features": {"A": 1}, "stabilize": ["B", "B"]})", "\"stabilize\" names 'B' twice"},
        {R"({"mesh": "a.obj", "features": {"A": 1}, "alpha": 2})", "\"alpha\" must be a number in [0, 1]"},
    };
    for (const auto& [text, message] : cases) {
        auto rig = parseRigFile(text, "r.json");
        ASSERT_FALSE(rig.ok()) << text;
        EXPECT_NE(rig.error().message.find(message), std::string::npos) << rig.error().message;
    }
}

}  // namespace
}  // namespace fd
