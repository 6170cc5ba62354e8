#version 450
// A flat rectangle in stage space, made from its corner and two edges (no vertex buffer): the
// headset's in-scene panel (textured with its ImGui picture), directly or through the mirror's
// reflection, or a pointing ray's thin ribbon.
layout(push_constant) uniform Push {
    mat4 viewProjection;  // stage space to clip space (the reflection's includes the reflection)
    vec4 corner;          // xyz: the top-left corner, stage space; w: the clip distance there
    vec4 across;          // xyz: the top edge, left to right (the picture's +x); w: the distance's change along it
    vec4 down;            // xyz: the left edge, top to bottom (the picture's +y); w: likewise
    vec4 colour;          // rgb: the flat colour, linear RGB; w: 1 textured, 0 flat colour
} pc;

layout(location = 0) out vec2 outUv;

out gl_PerVertex {
    vec4 gl_Position;
    float gl_ClipDistance[1];
};

// Two triangles over the unit square, in the picture's coordinates (0,0 top-left).
const vec2 kCorners[6] = vec2[](vec2(0, 0), vec2(0, 1), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(1, 0));

void main() {
    vec2 c = kCorners[gl_VertexIndex];
    outUv = c;
    vec3 p = pc.corner.xyz + c.x * pc.across.xyz + c.y * pc.down.xyz;
    // The distance to a plane is linear over the rectangle: the reflection keeps the user's
    // side of the glass's plane as scene.vert's does (a distance of 1 everywhere keeps it all).
    gl_ClipDistance[0] = pc.corner.w + c.x * pc.across.w + c.y * pc.down.w;
    gl_Position = pc.viewProjection * vec4(p, 1.0);
}
