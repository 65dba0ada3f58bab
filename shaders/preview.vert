#version 450
// The preview renderer's vertex stage: world-space position, normal and colour per vertex.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inColor;

layout(push_constant) uniform Camera {
    mat4 viewProjection;
    vec4 eye;  // xyz: camera position
    vec4 light;  // xyz: direction towards the key light; w: ambient share
} camera;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec3 albedo;

void main() {
    worldPosition = inPosition;
    worldNormal = inNormal;
    albedo = inColor;
    gl_Position = camera.viewProjection * vec4(inPosition, 1.0);
}
