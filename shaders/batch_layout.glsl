// The batch passes' inputs (see shared_layout.h): a push constant with the address of the
// slot's face records; every table, block and output reached through its device address
// (GL_EXT_buffer_reference), since a batch holds more faces than a stage may bind
// descriptors (lavapipe: 32 storage buffers), except the normals pass's inputs, which the
// batch gathers into three buffers of its own. Each workgroup belongs to one face.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Floats { float v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Ints { int v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer UInts { uint v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Vec4s { vec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer UVec4s { uvec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer OutputFloats { float v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer FaceRecords { FdFaceRecord face[]; };
layout(push_constant) uniform Push { FdBatchPushConstants pc; };
layout(std430, set = 0, binding = FD_BATCH_BINDING_FAN_OFFSETS) readonly buffer BatchFanOffsets { int batchFanOffsets[]; };
layout(std430, set = 0, binding = FD_BATCH_BINDING_FAN_RING) readonly buffer BatchFanRing { int batchFanRing[]; };
layout(std430, set = 0, binding = FD_BATCH_BINDING_DEFORMED) buffer BatchDeformed { vec4 batchDeformed[]; };


FaceRecords fdRecords() { return FaceRecords(uvec2(pc.recordsLow, pc.recordsHigh)); }

// The index of the face whose range of workgroups holds `group` (records sorted by their
// first group).
uint findFaceIndex(uint group, bool normalsPass) {
    FaceRecords records = fdRecords();
    uint lo = 0u, hi = pc.faceCount - 1u;
    while (lo < hi) {
        const uint mid = (lo + hi + 1u) / 2u;
        const uint first = normalsPass ? records.face[mid].firstNormalsGroup : records.face[mid].firstDeformGroup;
        if (first <= group) lo = mid;
        else hi = mid - 1u;
    }
    return lo;
}
