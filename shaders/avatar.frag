#version 450
#extension GL_GOOGLE_include_directive : require
// The avatar's surface: the material's base-colour factor (in the vertex colour) times its
// base-colour texture (glTF's baseColorTexture, sRGB, so sampling gives linear light), lit as
// everything else (lighting.glsl). A material without a texture samples the renderer's 1x1
// white texture, which leaves the factor as it is.
layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColour;
layout(location = 3) in vec2 inUv;

layout(set = 1, binding = 0) uniform sampler2D baseColour;

layout(location = 0) out vec4 outColour;

#include "lighting.glsl"

void main() {
    vec3 albedo = inColour.rgb * texture(baseColour, inUv).rgb;
    outColour = vec4(lightSurface(albedo, normalize(inNormal)), 1.0);
}
