#version 450
#extension GL_GOOGLE_include_directive : require
// The room, the mirror's body, the devices and step 2's dots, lit (lighting.glsl); the floor's
// grid. With kTranslucent (Pass::Translucent, the fitted spheres' shells) the vertex alpha is
// the surface's opacity and is blended; otherwise alpha 0 marks the floor.
layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColour;

layout(location = 0) out vec4 outColour;

layout(constant_id = 0) const bool kTranslucent = false;

#include "lighting.glsl"

// Lines every 0.5 m, a pixel or so wide at any distance (screen-space derivatives).
float gridLine(vec2 xz) {
    vec2 cell = xz / 0.5;
    vec2 d = abs(fract(cell - 0.5) - 0.5) / max(fwidth(cell), vec2(1e-4));
    return 1.0 - min(min(d.x, d.y), 1.0);
}

void main() {
    vec3 albedo = inColour.rgb;
    if (!kTranslucent && inColour.a < 0.5) albedo = mix(albedo, vec3(0.25, 0.21, 0.17), gridLine(inWorld.xz));
    outColour = vec4(lightSurface(albedo, normalize(inNormal)), kTranslucent ? inColour.a : 1.0);
}
