// Descriptor declarations shared by the facedrive compute shaders (see shared_layout.h).
layout(std430, set = 0, binding = FD_BINDING_REST_POSITIONS) readonly buffer RestPositions { float restPositions[]; };
layout(std430, set = 0, binding = FD_BINDING_PBW_FEATURE) readonly buffer PbwFeature { int pbwFeature[]; };
layout(std430, set = 0, binding = FD_BINDING_PBW_WEIGHT) readonly buffer PbwWeight { float pbwWeight[]; };
layout(std430, set = 0, binding = FD_BINDING_FEATURE_REST) readonly buffer FeatureRest { vec4 featureRest[]; };
layout(std430, set = 0, binding = FD_BINDING_GRBF_DISTANCE) readonly buffer GrbfDistance { float grbfDistance[]; };
layout(std430, set = 0, binding = FD_BINDING_GRBF_RADIUS) readonly buffer GrbfRadius { float grbfRadiusSquared[]; };
layout(std430, set = 0, binding = FD_BINDING_TRIANGLES) readonly buffer Triangles { int triangles[]; };
layout(std430, set = 0, binding = FD_BINDING_VERTEX_FACE_OFFSETS) readonly buffer VertexFaceOffsets { int vertexFaceOffsets[]; };
layout(std430, set = 0, binding = FD_BINDING_VERTEX_FACES) readonly buffer VertexFaces { int vertexFaces[]; };
layout(std430, set = 0, binding = FD_BINDING_FRAME) readonly buffer Frame { vec4 frameData[]; };
layout(std430, set = 0, binding = FD_BINDING_OUTPUT) buffer Output { float outData[]; };
layout(push_constant) uniform Push { FdPushConstants pc; };

uint outIndex(uint vertex, uint offset) { return pc.outBase + vertex * pc.outStride + offset; }
