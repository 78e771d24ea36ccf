#version 330 core
// The layer map: a textured quad over the ground area, drawn on top of everything.
layout(location = 0) in vec3 position;
layout(location = 2) in float param;
uniform mat4 viewProjection;
uniform vec4 area; // x0, y0, x1, y1 of the texture on the ground
out vec2 uv;
void main() {
    uv = (position.xy - area.xy) / (area.zw - area.xy);
    gl_Position = viewProjection * vec4(position, 1.0);
}
