#version 450
#extension GL_GOOGLE_include_directive : require
// The room, the mirror's body, the devices and step 2's dots, lit by scene.vert; the floor's
// grid. With kTranslucent (Pass::Translucent, the fitted spheres' shells) the vertex alpha is
// the surface's opacity and is blended; otherwise alpha 0 marks the floor.
layout(location = 0) in vec4 inColour;  // lit linear RGB, alpha
layout(location = 1) in vec2 inFloor;   // stage x and z, metres

layout(location = 0) out vec4 outColour;

layout(constant_id = 0) const bool kTranslucent = false;

#include "lighting.glsl"

const vec3 kGridAlbedo = vec3(0.25, 0.21, 0.17);

// Lines every 0.5 m, a pixel or so wide at any distance (screen-space derivatives).
float gridLine(vec2 xz) {
    vec2 cell = xz / 0.5;
    vec2 d = abs(fract(cell - 0.5) - 0.5) / max(fwidth(cell), vec2(1e-4));
    return 1.0 - min(min(d.x, d.y), 1.0);
}

void main() {
    vec3 colour = inColour.rgb;
    // The floor faces up, so its lines are lit as it is (the light is linear in the albedo:
    // mixing the lit colours is mixing the albedos, then lighting).
    if (!kTranslucent && inColour.a < 0.5)
        colour = mix(colour, kGridAlbedo * lightOf(vec3(0.0, 1.0, 0.0)), gridLine(inFloor));
    outColour = vec4(colour, kTranslucent ? inColour.a : 1.0);
}
