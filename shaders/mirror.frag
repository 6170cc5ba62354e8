#version 450
// The glass over the reflection: a faint cool tint, blended, so the mirror reads as a mirror.
// The stencil pass that marks the mirror's region uses it too, with colour writes off.
// scene.vert passes the glass's colour on unlit (its kUnlit).
layout(location = 0) in vec4 inColour;
layout(location = 1) in vec2 inFloor;  // unused; declared so scene.vert's outputs all have a reader

layout(location = 0) out vec4 outColour;

void main() {
    outColour = inColour;  // alpha is the tint's strength
}
