#version 330 core
// Lighting plus soft contact shadows from a top-down height map: whatever lies above a point darkens it,
// more when it is close above, so that "over" reads at a glance in the top view.
in vec3 worldPosition;
in vec3 worldNormal;
in float fraction;

uniform vec3 baseColor;
uniform vec3 eye;
uniform bool isGround;
/// Top-down height map: depth 0 at z = shadowTop, 1 at z = shadowTop - shadowRange.
uniform sampler2D heightMap;
uniform mat4 heightMapMatrix;
uniform float shadowTop;
uniform float shadowRange;
/// World units: the blur radius of the shadow and the height over which it fades.
uniform float shadowSoftness;
uniform float shadowFalloff;
/// Hover highlight: 0 none, 1 the stretch around hoverParam (ropes), 2 the whole object.
uniform int hoverMode;
uniform float hoverParam;
uniform float hoverWidth;
uniform float hoverPeriod;

out vec4 fragColor;

const vec2 disc[12] = vec2[](vec2(-0.326, -0.406), vec2(-0.840, -0.074), vec2(-0.696, 0.457),
                             vec2(-0.203, 0.621), vec2(0.962, -0.195), vec2(0.473, -0.480),
                             vec2(0.519, 0.767), vec2(0.185, -0.893), vec2(0.507, 0.064),
                             vec2(0.896, 0.412), vec2(-0.322, -0.933), vec2(-0.792, -0.598));

float occlusion(vec3 p) {
    vec4 h = heightMapMatrix * vec4(p, 1.0);
    vec2 uv = h.xy * 0.5 + 0.5;
    // heightMapMatrix maps world x, y linearly: one world unit is this many uv units.
    vec2 uvPerWorld = vec2(heightMapMatrix[0][0], heightMapMatrix[1][1]) * 0.5;
    float bias = 0.15 * shadowSoftness;
    float occ = 0.0;
    for (int i = 0; i < 12; ++i) {
        vec2 q = uv + disc[i] * shadowSoftness * uvPerWorld;
        float above = shadowTop - texture(heightMap, q).r * shadowRange;
        float dh = above - p.z - bias;
        occ += dh > 0.0 ? exp(-dh / shadowFalloff) : 0.0;
    }
    return occ / 12.0;
}

void main() {
    vec3 n = normalize(worldNormal);
    if (!gl_FrontFacing && !isGround) {
        n = -n;
    }
    vec3 color = baseColor;
    float shade = 1.0 - 0.62 * occlusion(worldPosition);
    if (isGround) {
        fragColor = vec4(color * shade, 1.0);
        return;
    }
    if (hoverMode == 2) {
        color = mix(color, vec3(1.0), 0.35);
    } else if (hoverMode == 1) {
        float d = abs(fraction - hoverParam);
        if (hoverPeriod > 0.0) {
            d = min(d, hoverPeriod - d);
        }
        color = mix(color, vec3(1.0), 0.4 * (1.0 - smoothstep(0.6 * hoverWidth, hoverWidth, d)));
    }
    vec3 light = normalize(vec3(0.35, 0.45, 1.0));
    vec3 view = normalize(eye - worldPosition);
    float diffuse = max(dot(n, light), 0.0);
    float specular = pow(max(dot(n, normalize(light + view)), 0.0), 48.0);
    // Hemisphere ambient: brighter for surfaces facing up.
    float ambient = 0.30 + 0.12 * n.z;
    vec3 lit = color * (ambient + 0.68 * diffuse) * shade + vec3(0.22 * specular * shade);
    fragColor = vec4(lit, 1.0);
}
