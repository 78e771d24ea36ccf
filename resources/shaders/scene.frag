#version 330 core
// Lighting plus soft contact shadows: whatever lies above a point darkens it, more when it is close above,
// so that "over" reads at a glance in the top view. The shadow is computed when the geometry changes (per
// vertex for objects, in a texture for the ground), not per frame.
in vec3 worldPosition;
in vec3 worldNormal;
in float fraction;
in float vertexOcclusion;

uniform vec3 baseColor;
uniform vec3 eye;
uniform bool isGround;
/// The ground's shadow: occlusion at z = 0 over the scene's area (groundMatrix maps world to its uv).
uniform sampler2D groundShadow;
uniform mat4 groundMatrix;
/// Hover highlight: 0 none, 1 the stretch around hoverParam (ropes), 2 the whole object.
uniform int hoverMode;
uniform float hoverParam;
uniform float hoverWidth;
uniform float hoverPeriod;

out vec4 fragColor;

void main() {
    if (isGround) {
        vec2 uv = (groundMatrix * vec4(worldPosition, 1.0)).xy * 0.5 + 0.5;
        float occ = texture(groundShadow, uv).r;
        fragColor = vec4(baseColor * (1.0 - 0.6 * occ), 1.0);
        return;
    }
    vec3 n = normalize(worldNormal);
    if (!gl_FrontFacing) {
        n = -n;
    }
    vec3 color = baseColor;
    if (hoverMode == 2) {
        color = mix(color, vec3(1.0), 0.35);
    } else if (hoverMode == 1) {
        float d = abs(fraction - hoverParam);
        if (hoverPeriod > 0.0) {
            d = min(d, hoverPeriod - d);
        }
        color = mix(color, vec3(1.0), 0.4 * (1.0 - smoothstep(0.6 * hoverWidth, hoverWidth, d)));
    }
    float shade = 1.0 - 0.5 * vertexOcclusion;
    vec3 light = normalize(vec3(0.35, 0.45, 1.0));
    vec3 view = normalize(eye - worldPosition);
    float diffuse = max(dot(n, light), 0.0);
    float specular = pow(max(dot(n, normalize(light + view)), 0.0), 48.0);
    // Hemisphere ambient: brighter for surfaces facing up.
    float ambient = 0.30 + 0.12 * n.z;
    vec3 lit = color * (ambient + 0.68 * diffuse) * shade + vec3(0.22 * specular * shade);
    fragColor = vec4(lit, 1.0);
}
