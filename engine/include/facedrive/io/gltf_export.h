#pragma once
/// \file gltf_export.h
/// An animation as a binary glTF 2.0 file (.glb) that game engines, Blender and three.js
/// load: the mesh in the file's vertex order (positions and rest normals, metres), the
/// animation's principal components as morph targets, and one animation of their
/// weights sampled at every frame's real time (LINEAR). docs/CLI.md, file formats, says
/// what the file holds and why.

#include <string>
#include <vector>

#include <facedrive/core/result.h>
#include <facedrive/io/morph_targets.h>
#include <facedrive/runtime/mesh.h>
#include <facedrive/runtime/rig_tables.h>

namespace fd {

struct GltfExportOptions {
    double rateHz = 0.0;          ///< frames per second of the animation (> 0)
    double metresPerUnit = 0.01;  ///< the mesh's units (glTF is in metres)
    MorphTargetOptions morph;
    /// Normal targets beside the position targets, where they at least halve the error of
    /// the file's normals: lit with the rest normals alone, a moving face is off by 16
    /// degrees at the 95th percentile on the Face Cap performance, by 0.2 with them
    /// (docs/CLI.md, export). They double the targets' size.
    bool normalTargets = true;
};

/// What an export wrote.
struct GltfExportReport {
    int components = 0;        ///< principal components kept
    int morphTargets = 0;      ///< targets in the file (each component's positive and negative side)
    double unexplained = 0.0;  ///< motion the components leave unexplained (MorphTargets::unexplained)
    size_t bytes = 0;
    /// 95th percentile over vertices and frames of the angle (degrees) between the true
    /// normals and the file's (with its normal targets, if any), and with the rest normals alone.
    double normalAngleP95 = 0.0, restNormalAngleP95 = 0.0;
    bool normalTargets = false;  ///< whether normal targets were written
    int blendshapeTargets = 0;   ///< the face's own shapes among the targets (formatGlbWithBlendshapes)
};

/// The .glb bytes of `frames` (each #V x 3 floats, the mesh's units) played at
/// options.rateHz. Every weight lies in [0, 1] (Blender clamps shape-key values there):
/// each component becomes two targets, its largest positive and its largest negative
/// excursion, the rest pose stays the file's mesh. `name` prefixes errors.
Result<std::string> formatGlb(const Mesh& mesh, const std::vector<std::vector<float>>& frames, const GltfExportOptions& options, const std::string& name,
                              GltfExportReport* report = nullptr);

/// The .glb of a performance evaluated with a blendshape basis: the face's own shapes as
/// morph targets (named as the basis names them) playing `weights` (frames x K), and
/// what they leave of `frames` (the interpolated residual) as corrective targets: its
/// principal components, as few as `options.morph` allows. No components at all where the
/// shapes carry the frames (blendshapes-only).
Result<std::string> formatGlbWithBlendshapes(const Mesh& mesh, const std::vector<std::vector<float>>& frames, const BlendshapeTable& table,
                                             const std::vector<std::string>& names, const std::vector<std::vector<float>>& weights,
                                             const GltfExportOptions& options, const std::string& name, GltfExportReport* report = nullptr);

/// formatGlbWithBlendshapes of shapes given as deltas (per shape #V x 3 floats, packed).
Result<std::string> formatGlbWithTargets(const Mesh& mesh, const std::vector<std::vector<float>>& frames, const std::vector<std::string>& names,
                                         std::vector<std::vector<float>> deltas, const std::vector<std::vector<float>>& weights,
                                         const GltfExportOptions& options, const std::string& name, GltfExportReport* report = nullptr);

/// formatGlb written to `path` atomically (nothing appears on an error).
Result<GltfExportReport> writeGlb(const Mesh& mesh, const std::vector<std::vector<float>>& frames, const GltfExportOptions& options, const std::string& path);

}  // namespace fd
