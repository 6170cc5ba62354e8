#version 450
#extension GL_GOOGLE_include_directive : require
// The avatar: linear blend skinning on the GPU from the joint palette (engine/skinning.h's,
// each joint's rest model space to stage space), four joints a vertex; lit here
// (lighting.glsl says why per vertex).
layout(location = 0) in vec3 inPosition;  // rest pose, the avatar's model space
layout(location = 1) in vec3 inNormal;
layout(location = 2) in uvec4 inJoints;
layout(location = 3) in vec4 inWeights;
layout(location = 4) in vec2 inUv;        // TEXCOORD_0, for the base-colour texture

layout(std430, set = 0, binding = 0) readonly buffer Palette {
    mat4 joint[];
} palette;

layout(push_constant) uniform Push {
    mat4 viewProjection;
    vec4 clipPlane;
    vec4 colour;    // the material's base colour, linear RGBA
    vec4 material;  // x: the alpha cutoff (avatar.frag); y: 1 for an unlit material
} pc;

// A double-sided material: its back faces are lit as facing the other way (glTF's rule).
layout(constant_id = 2) const bool kTwoSided = false;

layout(location = 0) out vec3 outLit;      // the material's colour times lightOf, linear RGB
layout(location = 1) out vec2 outUv;
layout(location = 2) out vec3 outLitBack;  // the same for the back face (kTwoSided)

out gl_PerVertex {
    vec4 gl_Position;
    float gl_ClipDistance[1];
};

#include "lighting.glsl"

void main() {
    mat4 skin = inWeights.x * palette.joint[inJoints.x] + inWeights.y * palette.joint[inJoints.y] +
                inWeights.z * palette.joint[inJoints.z] + inWeights.w * palette.joint[inJoints.w];
    vec4 world = skin * vec4(inPosition, 1.0);
    // The bones' stretch along their axes (step 3) is mild, so the blended matrix's upper 3x3
    // turns normals well enough, normalised after.
    const vec3 n = normalize(mat3(skin) * inNormal);
    const bool unlit = pc.material.y > 0.5;  // KHR_materials_unlit: the colour as it is
    outLit = pc.colour.rgb * (unlit ? vec3(1.0) : lightOf(n));
    outLitBack = kTwoSided ? pc.colour.rgb * (unlit ? vec3(1.0) : lightOf(-n)) : vec3(0.0);
    outUv = inUv;
    gl_ClipDistance[0] = dot(pc.clipPlane, world);
    gl_Position = pc.viewProjection * world;
}
