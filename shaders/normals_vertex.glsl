// Area-weighted unit vertex normals of the deformed mesh: each vertex walks its fans of
// triangles (facedrive/runtime/vertex_normals.h: one neighbour load per triangle), no atomics.
// Shared by normals.comp (one face) and normals_batch.comp; the includer defines
// fdFanOffset, fdFanRing, fdDeformed and fdWriteNormal.
vec3 vertexNormal(uint v) {
    const vec3 P = fdDeformed(v);
    vec3 n = vec3(0.0);
    vec3 e1 = vec3(0.0);
    bool open = false;
    for (int k = fdFanOffset(v); k < fdFanOffset(v + 1u); ++k) {
        const int r = fdFanRing(uint(k));
        if (r < 0) { open = false; continue; }  // a second fan starts
        const vec3 e2 = fdDeformed(uint(r)) - P;
        if (open) n += cross(e1, e2);
        e1 = e2;
        open = true;
    }
    const float len = length(n);
    return len > 0.0 ? n / len : vec3(0.0);
}
