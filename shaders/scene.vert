#version 450
#extension GL_GOOGLE_include_directive : require
// The room, the mirror and the device models: triangles already in stage space, lit here
// (lighting.glsl says why per vertex).
layout(location = 0) in vec3 inPosition;  // stage space, metres
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColour;    // linear RGB; alpha 0 marks the floor's grid

layout(push_constant) uniform Push {
    mat4 viewProjection;  // stage space to clip space (the mirror's pass includes the reflection)
    vec4 clipPlane;       // the mirror's pass keeps dot(plane, p) >= 0; (0,0,0,1) keeps all
    vec4 colour;          // the skinned pass's material colour; unused here
} pc;

// The glass (mirror.frag): its tint passed on as it is, not lit.
layout(constant_id = 1) const bool kUnlit = false;

layout(location = 0) out vec4 outColour;  // lit linear RGB (the albedo times lightOf); alpha as given
layout(location = 1) out vec2 outFloor;   // stage x and z, metres: the floor's grid (lit.frag)

out gl_PerVertex {
    vec4 gl_Position;
    float gl_ClipDistance[1];
};

#include "lighting.glsl"

void main() {
    outColour = kUnlit ? inColour : vec4(inColour.rgb * lightOf(normalize(inNormal)), inColour.a);
    outFloor = inPosition.xz;
    gl_ClipDistance[0] = dot(pc.clipPlane, vec4(inPosition, 1.0));
    gl_Position = pc.viewProjection * vec4(inPosition, 1.0);
}
