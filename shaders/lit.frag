#version 450
// Simple, pleasant light: a hemisphere of sky above and warm ground below for the ambient,
// and one directional light (a high sun over the user's left shoulder) for shape.
layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColour;

layout(location = 0) out vec4 outColour;

const vec3 kSky = vec3(0.62, 0.70, 0.82);
const vec3 kGround = vec3(0.30, 0.26, 0.22);
const vec3 kSunColour = vec3(1.00, 0.95, 0.85);
const vec3 kToSun = normalize(vec3(-0.35, 1.0, 0.45));

// Lines every 0.5 m, a pixel or so wide at any distance (screen-space derivatives).
float gridLine(vec2 xz) {
    vec2 cell = xz / 0.5;
    vec2 d = abs(fract(cell - 0.5) - 0.5) / max(fwidth(cell), vec2(1e-4));
    return 1.0 - min(min(d.x, d.y), 1.0);
}

void main() {
    vec3 albedo = inColour.rgb;
    if (inColour.a < 0.5) albedo = mix(albedo, vec3(0.25, 0.21, 0.17), gridLine(inWorld.xz));
    vec3 n = normalize(inNormal);
    vec3 ambient = mix(kGround, kSky, 0.5 + 0.5 * n.y);
    float diffuse = max(dot(n, kToSun), 0.0);
    vec3 lit = albedo * (0.6 * ambient + 0.65 * diffuse * kSunColour);
    outColour = vec4(lit, 1.0);
}
