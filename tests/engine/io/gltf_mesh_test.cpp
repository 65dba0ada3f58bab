// The glTF reader against files that claim more than they hold: every count and offset is
// checked against the buffers before anything is allocated for it.
#include <facedrive/io/gltf_mesh.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fd {
namespace {

namespace fs = std::filesystem;

/// A one-triangle .gltf whose POSITION accessor is `position` (JSON), its 36-byte buffer
/// inline; written beside the test's temporary folder.
std::string triangleGltf(const std::string& name, const std::string& position) {
    // Three float32 vertices (0,0,0), (1,0,0), (0,1,0), base64.
    const std::string buffer = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
    const std::string json = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
                             R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"accessors":[)" +
                             position +
                             R"(],"bufferViews":[{"buffer":0,"byteLength":36}],)"
                             R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" +
                             buffer + R"("}]})";
    const fs::path path = fs::temp_directory_path() / ("facedrive_gltf_" + name + ".gltf");
    std::ofstream(path) << json;
    return path.string();
}

TEST(GltfMesh, ReadsATriangle) {
    const std::string path = triangleGltf("ok", R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","max":[1,1,0],"min":[0,0,0]})");
    auto g = readGltfMesh(path);
    fs::remove(path);
    ASSERT_TRUE(g.ok()) << g.error().message;
    EXPECT_EQ(g->mesh.vertexCount(), 3);
    EXPECT_EQ(g->mesh.triangleCount(), 1);
    EXPECT_DOUBLE_EQ(g->mesh.vertices(1, 0), 1.0);
    EXPECT_EQ(g->uvs.rows(), 0);  // no TEXCOORD_0
}

TEST(GltfMesh, ACountBeyondItsBufferIsRefusedBeforeAnythingIsAllocated) {
    // 2^31 - 1 vertices claimed over a 36-byte buffer: 48 GB if it were allocated first.
    const std::string huge = triangleGltf("huge", R"({"bufferView":0,"componentType":5126,"count":2147483647,"type":"VEC3","max":[1,1,0],"min":[0,0,0]})");
    auto g = readGltfMesh(huge);
    fs::remove(huge);
    ASSERT_FALSE(g.ok());
    EXPECT_NE(g.error().message.find("do not fit in buffer view 0"), std::string::npos) << g.error().message;
    EXPECT_NE(g.error().message.find("facedrive_gltf_huge.gltf"), std::string::npos) << g.error().message;
    // A sparse accessor without a view: zeros, but never more than the file has bytes.
    const std::string sparse =
        triangleGltf("sparse", R"({"componentType":5126,"count":2147483647,"type":"VEC3","max":[1,1,0],"min":[0,0,0],)"
                               R"("sparse":{"count":2147483647,"indices":{"bufferView":0,"componentType":5125},"values":{"bufferView":0}}})");
    auto s = readGltfMesh(sparse);
    fs::remove(sparse);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("claims 2147483647 elements"), std::string::npos) << s.error().message;
}

}  // namespace
}  // namespace fd
