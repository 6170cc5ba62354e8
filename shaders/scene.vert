#version 450
// The room, the mirror and the device models: triangles already in stage space.
layout(location = 0) in vec3 inPosition;  // stage space, metres
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColour;    // linear RGB; alpha 0 marks the floor's grid

layout(push_constant) uniform Push {
    mat4 viewProjection;  // stage space to clip space (the mirror's pass includes the reflection)
    vec4 clipPlane;       // the mirror's pass keeps dot(plane, p) >= 0; (0,0,0,1) keeps all
    vec4 colour;          // the skinned pass's material colour; unused here
} pc;

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec4 outColour;

out gl_PerVertex {
    vec4 gl_Position;
    float gl_ClipDistance[1];
};

void main() {
    outWorld = inPosition;
    outNormal = inNormal;
    outColour = inColour;
    gl_ClipDistance[0] = dot(pc.clipPlane, vec4(inPosition, 1.0));
    gl_Position = pc.viewProjection * vec4(inPosition, 1.0);
}
