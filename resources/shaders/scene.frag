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

// Interleaved gradient noise: a per-pixel rotation of the sample spiral, so that the taps blur into fine
// grain instead of showing as rings.
float noise(vec2 pixel) {
    return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

float occlusion(vec3 p) {
    vec4 h = heightMapMatrix * vec4(p, 1.0);
    vec2 uv = h.xy * 0.5 + 0.5;
    // heightMapMatrix maps world x, y linearly: one world unit is this many uv units.
    vec2 uvPerWorld = vec2(heightMapMatrix[0][0], heightMapMatrix[1][1]) * 0.5;
    float bias = 0.08 * shadowSoftness;
    float spin = 6.2831853 * noise(gl_FragCoord.xy);
    const int taps = 16;
    float occ = 0.0;
    for (int i = 0; i < taps; ++i) {
        // Vogel spiral: even coverage of the disc.
        float r = sqrt((float(i) + 0.5) / float(taps));
        float a = float(i) * 2.3999632 + spin;
        vec2 q = uv + vec2(cos(a), sin(a)) * r * shadowSoftness * uvPerWorld;
        float above = shadowTop - texture(heightMap, q).r * shadowRange;
        float dh = above - p.z - bias;
        occ += smoothstep(0.0, 2.0 * bias, dh) * exp(-max(dh, 0.0) / shadowFalloff);
    }
    return occ / float(taps);
}

void main() {
    vec3 n = normalize(worldNormal);
    if (!gl_FrontFacing && !isGround) {
        n = -n;
    }
    vec3 color = baseColor;
    float occ = occlusion(worldPosition);
    float shade = 1.0 - (isGround ? 0.6 : 0.5) * occ;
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
