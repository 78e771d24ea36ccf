#version 330 core
// Objects and the ground: world-space position and normal for lighting and the contact shadows.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float param;

uniform mat4 viewProjection;

out vec3 worldPosition;
out vec3 worldNormal;
out float fraction;

void main() {
    worldPosition = position;
    worldNormal = normal;
    fraction = param;
    gl_Position = viewProjection * vec4(position, 1.0);
}
