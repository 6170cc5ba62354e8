#version 450
// The avatar's surface: the material's base-colour factor, lit per vertex (skinned.vert), times
// its base-colour texture (glTF's baseColorTexture, sRGB, so sampling gives linear light). A
// material without a texture is drawn by the pipeline without kTextured, which samples nothing
// (what the renderer's 1x1 white texture would give, without sampling it for every pixel).
layout(location = 0) in vec3 inLit;
layout(location = 1) in vec2 inUv;

layout(set = 1, binding = 0) uniform sampler2D baseColour;

layout(constant_id = 0) const bool kTextured = true;

layout(location = 0) out vec4 outColour;

void main() {
    outColour = vec4(kTextured ? inLit * texture(baseColour, inUv).rgb : inLit, 1.0);
}
