#include <facedrive/video/video_rig.h>

#include <facedrive/io/mesh_file.h>
#include <facedrive/standalone/standalone_device.h>
#include <facedrive/video/mesh_colors.h>
#include <facedrive/video/video_source.h>

namespace fd::video {

Result<MadeVideoRig> makeVideoRig(RigRequest request, const std::string& videoPath, const std::string& texturePath, MeshLandmarkOptions options) {
    if (!request.landmarks.empty())
        return makeOptionError(ErrorCode::InvalidInput, "landmarks", "a rig for videos finds its landmarks itself; landmarks align a capture");
    MadeVideoRig rig;
    {
        auto source = VideoSource::open(videoPath);
        if (!source) return source.error();
        rig.videoDescription = (*source)->description();
    }
    auto mesh = readMeshFile(request.meshPath);
    if (!mesh) return mesh.error();
    if (!texturePath.empty()) {
        auto colors = meshTextureColors(request.meshPath, texturePath, mesh->vertexCount());
        if (!colors) return colors.error();
        options.colors = std::move(*colors);
    }
    auto device = standalone::StandaloneDevice::create();
    if (!device) return device.error();
    auto found = findMeshLandmarks(**device, *mesh, options, request.meshPath);
    if (!found) return found.error();
    rig.landmarks = std::move(*found);
    request.features = rig.landmarks.features;
    auto made = makeRig(request);
    if (!made) return made.error();
    rig.made = std::move(*made);
    return rig;
}

}  // namespace fd::video
