#include <facedrive/io/basis_transfer.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

#include <facedrive/capture/rig_fitting.h>
#include <facedrive/core/atomic_file.h>
#include <facedrive/core/quoted_text.h>
#include <facedrive/io/animation.h>
#include <facedrive/io/blendshape_files.h>
#include <facedrive/io/gltf_export.h>
#include <facedrive/io/mesh_file.h>
#include <facedrive/mesh/mesh_topology.h>
#include <facedrive/mesh/obj_reader.h>
#include <facedrive/mesh/seams.h>
#include <facedrive/mesh/surface_query.h>

namespace fd {
namespace {

constexpr int kAlignmentSamples = 80;  // template points the similarity search aligns, spread out (rig's search is quadratic in them)

std::string sampleLabel(int vertex) { return "template vertex " + std::to_string(vertex); }

/// A spread-out sample of the template's face (the front of its skin, +Z by the glTF
/// convention templates follow; the skin its largest connected part, not the eyes, teeth
/// or tongue inside it) and every landmark, as a one-frame capture for rig fitting's
/// alignment search: a cap of points, as a face's markers are.
MarkerSet alignmentCloud(const Mesh& templ, const SurfacePoints& points, const std::vector<std::pair<int, int>>& landmarks) {
    const Mesh welded = weldSeams(templ, points);
    std::vector<int> component;
    const int parts = connectedComponents(welded, component);
    std::vector<int> size(parts, 0);
    for (int c : component) ++size[c];
    const int skin = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
    const Eigen::MatrixX3d normals = areaWeightedNormals(welded.vertices, welded.triangles);
    // Farthest-point sampling: each next sample the point farthest from those taken.
    std::vector<int> vertices;
    Eigen::VectorXd distance = Eigen::VectorXd::Constant(points.pointCount(), std::numeric_limits<double>::infinity());
    int candidates = 0, next = -1;
    for (int p = 0; p < points.pointCount(); ++p) {
        if (component[p] != skin || !(normals(p, 2) > 0.5)) distance[p] = -1;  // never taken
        else if (++candidates == 1) next = p;
    }
    for (int s = 0; s < std::min(kAlignmentSamples, candidates); ++s) {
        vertices.push_back(points.vertexOfPoint[next]);
        for (int p = 0; p < points.pointCount(); ++p)
            if (distance[p] >= 0)
                distance[p] = std::min(distance[p], (templ.vertices.row(points.vertexOfPoint[p]) - templ.vertices.row(vertices.back())).norm());
        distance.maxCoeff(&next);
    }
    for (const auto& [t, h] : landmarks)
        if (std::find(vertices.begin(), vertices.end(), t) == vertices.end()) vertices.push_back(t);
    MarkerSet cloud;
    cloud.positions.resize(1, 3 * static_cast<Eigen::Index>(vertices.size()));
    for (size_t i = 0; i < vertices.size(); ++i) {
        cloud.labels.push_back(sampleLabel(vertices[i]));
        cloud.positions.block<1, 3>(0, 3 * i) = templ.vertices.row(vertices[i]);
    }
    return cloud;
}

Result<void> writeShapes(const TransferRequest& request, const Mesh& head, const BlendshapeSet& shapes) {
    const int K = static_cast<int>(shapes.names.size()), V = head.vertexCount();
    if (hasExtension(request.outPath, ".glb")) {
        // The head, its shapes as named targets, and an animation showing each in turn (a second each).
        std::vector<std::vector<float>> deltas(K, std::vector<float>(3 * static_cast<size_t>(V)));
        std::vector<std::vector<float>> frames(K + 1, std::vector<float>(3 * static_cast<size_t>(V)));
        std::vector<std::vector<float>> weights(K + 1, std::vector<float>(K, 0.0f));
        for (int v = 0; v < V; ++v)
            for (int c = 0; c < 3; ++c) {
                frames[0][3 * v + c] = static_cast<float>(head.vertices(v, c));
                for (int k = 0; k < K; ++k) {
                    deltas[k][3 * v + c] = static_cast<float>(shapes.deltas[k](v, c));
                    frames[k + 1][3 * v + c] = static_cast<float>(head.vertices(v, c) + shapes.deltas[k](v, c));
                }
            }
        for (int k = 0; k < K; ++k) weights[k + 1][k] = 1.0f;
        GltfExportOptions options;
        options.rateHz = 1.0;
        options.metresPerUnit = 1.0;  // the head's own units, as it came
        auto bytes = formatGlbWithTargets(head, frames, shapes.names, std::move(deltas), weights, options, request.outPath);
        if (!bytes) return bytes.error();
        return writeFileAtomically(request.outPath, *bytes);
    }
    for (const std::string& name : shapes.names)  // each becomes a file name in the folder
        if (name.empty() || name[0] == '.' || name.find_first_of("/\\") != std::string::npos)
            return makeError(ErrorCode::InvalidInput, "the shape " + quote(name) + " cannot be a file name in " + request.outPath + " (write a .glb instead)");
    auto folder = AtomicFolderWriter::open(request.outPath, "transferred shapes");
    if (!folder) return folder.error();
    for (int k = 0; k < K; ++k)
        if (auto written = folder->write(shapes.names[k] + ".obj", formatObj(head.vertices + shapes.deltas[k], head.triangles)); !written) return written;
    return folder->commit();
}

}  // namespace

Result<TransferReport> transferBasis(const TransferRequest& request) {
    const auto start = std::chrono::steady_clock::now();
    auto templ = readMeshFile(request.templatePath);
    if (!templ) return templ.error();
    const std::string basisPath = request.templateBasis.empty() ? request.templatePath : request.templateBasis;
    auto shapes = readBlendshapes(basisPath, *templ);
    if (!shapes) return shapes.error();
    if (shapes->names.empty()) return makeError(ErrorCode::InvalidInput, basisPath + ": the template has no blendshapes to transfer");
    auto head = readMeshFile(request.headPath);
    if (!head) return head.error();
    for (const auto& [t, h] : request.landmarks) {
        if (t < 0 || t >= templ->vertexCount())
            return makeOptionError(ErrorCode::InvalidInput, "landmarks", request.templatePath + " has no vertex " + std::to_string(t));
        if (h < 0 || h >= head->vertexCount())
            return makeOptionError(ErrorCode::InvalidInput, "landmarks", request.headPath + " has no vertex " + std::to_string(h));
    }
    if (!request.landmarks.empty() && request.landmarks.size() < 3)
        return makeOptionError(ErrorCode::InvalidInput, "landmarks", "three or more template:head pairs are needed, or none");

    // Place the template on the head as `rig` places a capture: a similarity, searched.
    const SurfacePoints templatePoints = findSurfacePoints(*templ);
    RigFitOptions fit;
    fit.captureUp = Eigen::Vector3d::UnitY();  // glTF's convention, and most templates'
    fit.poorFitSpacing = 1.0;                  // a template is another face: registration judges the fit
    fit.offSkinSpacing = 1.0;
    for (const auto& [t, h] : request.landmarks) fit.landmarks.emplace_back(sampleLabel(t), h);
    auto placed = fitMarkersToMesh(*head, alignmentCloud(*templ, templatePoints, request.landmarks), fit, request.templatePath);
    if (!placed) return prefixed(placed.error(), "placing the template on the head: ");
    TransferReport report;
    report.alignment = placed->transform;
    report.startsTried = placed->startsTried;
    const SimilarityTransform& T = placed->transform;
    Mesh aligned = *templ;
    for (int v = 0; v < aligned.vertexCount(); ++v) aligned.vertices.row(v) = T.apply(templ->vertices.row(v));
    BlendshapeSet alignedShapes = *shapes;
    for (auto& d : alignedShapes.deltas) d = (T.scale * d * T.rotation.transpose()).eval();

    // Registered onto the head, judged.
    const SurfaceQuery headSurface(*head);
    report.headEdge = meanEdgeLength(headSurface.mesh);
    RegistrationOptions registration = request.registration;
    for (const auto& [t, h] : request.landmarks) registration.landmarks.push_back({t, head->vertices.row(h).transpose()});
    auto registered = registerTemplate(aligned, headSurface, registration);
    if (!registered) return registered.error();
    std::vector<double> distances;
    for (int v = 0; v < templ->vertexCount(); ++v)
        if (registered->pulled[v]) distances.push_back(registered->distance[v] / report.headEdge);
    report.templateVertices = templ->vertexCount();
    report.headVertices = head->vertexCount();
    report.reached = double(distances.size()) / templ->vertexCount();
    if (!distances.empty()) {
        std::sort(distances.begin(), distances.end());
        report.residualEdges = distances[distances.size() / 2];
        report.residualP90Edges = distances[distances.size() * 9 / 10];
    }
    char figures[160];
    std::snprintf(figures, sizeof figures, "%.0f%% of the template reaches the head, %.2f head edge lengths from it (median)", 100 * report.reached,
                  report.residualEdges);
    if (report.reached < 1.0 / 3.0 || report.residualEdges > request.poorFitEdges)
        return makeOptionError(ErrorCode::InvalidInput, "landmarks",
                               request.templatePath + " does not fit " + request.headPath + ": " + figures +
                                   "; give three or more landmarks, template vertex to head vertex, at the eye corners, the nose tip and the mouth corners");

    auto transferred = transferShapes(aligned, alignedShapes, registered->vertices, *head, request.transfer);
    if (!transferred) return transferred.error();
    report.names = transferred->shapes.names;
    report.templateMagnitude = transferred->templateMagnitude;
    report.headMagnitude = transferred->headMagnitude;
    report.covered =
        double(std::count_if(transferred->coverage.begin(), transferred->coverage.end(), [](double c) { return c >= 0.5; })) / std::max(1, head->vertexCount());
    if (auto written = writeShapes(request, *head, transferred->shapes); !written) return written.error();
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

}  // namespace fd
