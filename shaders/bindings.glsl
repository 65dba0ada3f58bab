// Descriptor declarations shared by the facedrive compute shaders (see shared_layout.h).
layout(std430, set = 0, binding = FD_BINDING_REST_POSITIONS) readonly buffer RestPositions { float restPositions[]; };
layout(std430, set = 0, binding = FD_BINDING_PBW_FEATURE) readonly buffer PbwFeature { int pbwFeature[]; };
layout(std430, set = 0, binding = FD_BINDING_PBW_WEIGHT) readonly buffer PbwWeight { float pbwWeight[]; };
layout(std430, set = 0, binding = FD_BINDING_GRBF_DISTANCE) readonly buffer GrbfDistance { float grbfDistance[]; };
layout(std430, set = 0, binding = FD_BINDING_FAN_OFFSETS) readonly buffer FanOffsets { int fanOffsets[]; };
layout(std430, set = 0, binding = FD_BINDING_FAN_RING) readonly buffer FanRing { int fanRing[]; };
layout(std430, set = 0, binding = FD_BINDING_BIHARMONIC_FEATURE) readonly buffer BiharmonicFeature { uvec4 biharmonicFeature[]; };  // 4 of a vertex's slots each (compact: packed)
layout(std430, set = 0, binding = FD_BINDING_BIHARMONIC_WEIGHT) readonly buffer BiharmonicWeight { vec4 biharmonicWeight[]; };
layout(std430, set = 0, binding = FD_BINDING_BLEND_BLOCKS) readonly buffer BlendBlocks { uint blendBlocks[]; };
layout(std430, set = 0, binding = FD_BINDING_BLEND_SHAPES) readonly buffer BlendShapes { uint blendShapes[]; };
layout(std430, set = 0, binding = FD_BINDING_BLEND_DELTAS) readonly buffer BlendDeltas { float blendDeltas[]; };
layout(std140, set = 0, binding = FD_BINDING_FRAME) uniform Frame { vec4 frameData[2 * FD_MAX_FEATURES]; };
layout(std140, set = 0, binding = FD_BINDING_KERNEL) uniform Kernel {
    vec4 center[FD_MAX_FEATURES];
    vec4 coeff[FD_MAX_FEATURES];
};
layout(std430, set = 0, binding = FD_BINDING_OUTPUT) buffer Output { float outData[]; };
layout(std430, set = 0, binding = FD_BINDING_DEFORMED) buffer Deformed { vec4 deformedPositions[]; };
layout(push_constant) uniform Push { FdPushConstants pc; };

uint outIndex(uint vertex, uint offset) { return pc.outBase + vertex * pc.outStride + offset; }
