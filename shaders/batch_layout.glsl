// The batch passes' inputs (see shared_layout.h): a push constant with the address of the
// slot's face records; every table, block and output reached through its device address
// (GL_EXT_buffer_reference), since a batch holds more faces than a stage may bind
// descriptors (lavapipe: 32 storage buffers). Each workgroup belongs to one face.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Floats { float v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Ints { int v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Vec4s { vec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer UVec4s { uvec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer OutputFloats { float v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) buffer DeformedVec4s { vec4 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer FaceRecords { FdFaceRecord face[]; };
layout(push_constant) uniform Push { FdBatchPushConstants pc; };

FdFaceRecord fdFace;  // this workgroup's face

uvec2 fdAddress(uint which) { return uvec2(fdFace.address[2u * which], fdFace.address[2u * which + 1u]); }

// The face whose range of workgroups holds `group` (records sorted by their first group).
void findFace(uint group, bool normalsPass) {
    FaceRecords records = FaceRecords(uvec2(pc.recordsLow, pc.recordsHigh));
    uint lo = 0u, hi = pc.faceCount - 1u;
    while (lo < hi) {
        const uint mid = (lo + hi + 1u) / 2u;
        const uint first = normalsPass ? records.face[mid].firstNormalsGroup : records.face[mid].firstDeformGroup;
        if (first <= group) lo = mid;
        else hi = mid - 1u;
    }
    fdFace = records.face[lo];
}
