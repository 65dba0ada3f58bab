#include <facedrive/video/mesh_colors.h>

#include <facedrive/core/quoted_text.h>
#include <facedrive/io/gltf_mesh.h>
#include <facedrive/preview/preview_colors.h>
#include <facedrive/preview/vertex_texture.h>
#include <facedrive/video/video_source.h>

namespace fd::video {

Result<std::vector<float>> meshTextureColors(const std::string& meshPath, const std::string& imagePath, int vertexCount) {
    if (!isGltfPath(meshPath))
        return makeOptionError(ErrorCode::InvalidInput, "texture",
                               quote(meshPath) + ": a texture is read through a glTF mesh's UVs (TEXCOORD_0); this is no glTF file");
    auto gltf = readGltfMesh(meshPath);
    if (!gltf) return gltf.error();
    if (gltf->uvs.rows() == 0) return makeOptionError(ErrorCode::InvalidInput, "texture", quote(meshPath) + ": the mesh has no UVs (TEXCOORD_0)");
    if (gltf->uvs.rows() != vertexCount)
        return makeOptionError(ErrorCode::InvalidInput, "texture",
                               quote(meshPath) + ": " + std::to_string(gltf->uvs.rows()) + " UVs for " + std::to_string(vertexCount) + " vertices");
    auto image = readImage(imagePath);
    if (!image) return image.error();
    return preview::textureColors(gltf->uvs, image->rgb, image->width, image->height, preview::kSkin);
}

}  // namespace fd::video
