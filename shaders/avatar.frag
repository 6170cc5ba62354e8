#version 450
// The avatar's surface: the material's base-colour factor, lit per vertex (skinned.vert), times
// its base-colour texture (glTF's baseColorTexture, sRGB, so sampling gives linear light). A
// material without a texture is drawn by the pipeline without kTextured, which samples nothing
// (what the renderer's 1x1 white texture would give, without sampling it for every pixel).
// Its alpha (the factor's times the texture's) follows glTF's alphaMode: ignored (opaque), a
// cut-out at the material's cutoff (mask), or blended. A double-sided material's back faces
// take the back face's light.
layout(location = 0) in vec3 inLit;
layout(location = 1) in vec2 inUv;
layout(location = 2) in vec3 inLitBack;

layout(set = 1, binding = 0) uniform sampler2D baseColour;

layout(push_constant) uniform Push {
    mat4 viewProjection;
    vec4 clipPlane;
    vec4 colour;    // the material's base colour, linear RGBA
    vec4 material;  // x: the alpha cutoff; y: unlit (skinned.vert's)
} pc;

layout(constant_id = 0) const bool kTextured = true;
layout(constant_id = 1) const int kAlpha = 0;  // 0 opaque, 1 mask, 2 blend (AlphaMode)
layout(constant_id = 2) const bool kTwoSided = false;

layout(location = 0) out vec4 outColour;

void main() {
    const vec4 texel = kTextured ? texture(baseColour, inUv) : vec4(1.0);
    const float alpha = pc.colour.a * texel.a;
    // A discard only in the masked pipeline: elsewhere lavapipe keeps its early depth test.
    if (kAlpha == 1 && alpha < pc.material.x) discard;
    const vec3 lit = kTwoSided && !gl_FrontFacing ? inLitBack : inLit;
    outColour = vec4(lit * texel.rgb, kAlpha == 2 ? alpha : 1.0);
}
