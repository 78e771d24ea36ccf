#version 330 core
// Objects and the ground: world-space position and normal for lighting, and the contact-shadow amount
// baked per vertex (objects) or looked up per pixel from a ground texture (the ground).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float param;
layout(location = 3) in float occlusion;

uniform mat4 viewProjection;

out vec3 worldPosition;
out vec3 worldNormal;
out float fraction;
out float vertexOcclusion;

void main() {
    worldPosition = position;
    worldNormal = normal;
    fraction = param;
    vertexOcclusion = occlusion;
    gl_Position = viewProjection * vec4(position, 1.0);
}
