#version 450
// A flat rectangle in stage space, made from its corner and two edges (no vertex buffer): the
// headset's in-scene panel (textured with its ImGui picture) or a pointing ray's thin ribbon.
layout(push_constant) uniform Push {
    mat4 viewProjection;  // stage space to clip space
    vec4 corner;          // xyz: the top-left corner, stage space; w: 1 textured, 0 flat colour
    vec4 across;          // xyz: the top edge, left to right (the picture's +x)
    vec4 down;            // xyz: the left edge, top to bottom (the picture's +y)
    vec4 colour;          // the flat colour, linear RGB
} pc;

layout(location = 0) out vec2 outUv;

// Two triangles over the unit square, in the picture's coordinates (0,0 top-left).
const vec2 kCorners[6] = vec2[](vec2(0, 0), vec2(0, 1), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(1, 0));

void main() {
    vec2 c = kCorners[gl_VertexIndex];
    outUv = c;
    vec3 p = pc.corner.xyz + c.x * pc.across.xyz + c.y * pc.down.xyz;
    gl_Position = pc.viewProjection * vec4(p, 1.0);
}
