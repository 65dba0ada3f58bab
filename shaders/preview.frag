#version 450
// Two-sided diffuse lighting with white lights only, so a pixel is its albedo times a
// scalar: overlays keep their hue (the error test relies on it).
layout(push_constant) uniform Camera {
    mat4 viewProjection;
    vec4 eye;
    vec4 light;
} camera;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec3 albedo;
layout(location = 0) out vec4 color;

void main() {
    const vec3 toEye = normalize(camera.eye.xyz - worldPosition);
    vec3 n = length(worldNormal) > 0.0 ? normalize(worldNormal) : toEye;
    if (dot(n, toEye) < 0.0) n = -n;  // inside of the mouth and eyes, or the back of a sheet
    const float key = max(dot(n, normalize(camera.light.xyz)), 0.0);
    const float head = max(dot(n, toEye), 0.0);
    const float ambient = camera.light.w;
    color = vec4(albedo * (ambient + (1.0 - ambient) * (0.7 * key + 0.3 * head)), 1.0);
}
