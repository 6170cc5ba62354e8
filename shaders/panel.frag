#version 450
// The panel's picture as ImGui drew it (sRGB-encoded values in a UNORM image, as ImGui means
// its colours), decoded to linear for the eyes' sRGB images; or a ray's flat colour.
layout(push_constant) uniform Push {
    mat4 viewProjection;
    vec4 corner;
    vec4 across;
    vec4 down;
    vec4 colour;  // rgb: linear RGB; w: 1 textured, 0 flat colour
} pc;

layout(set = 0, binding = 0) uniform sampler2D panelPicture;

layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColour;

void main() {
    if (pc.colour.w > 0.5) {
        vec3 encoded = texture(panelPicture, inUv).rgb;
        outColour = vec4(pow(encoded, vec3(2.2)), 1.0);
    } else {
        outColour = vec4(pc.colour.rgb, 1.0);
    }
}
