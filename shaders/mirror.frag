#version 450
// The glass over the reflection: a faint cool tint, blended, so the mirror reads as a mirror.
// The stencil pass that marks the mirror's region uses it too, with colour writes off.
layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColour;

layout(location = 0) out vec4 outColour;

void main() {
    outColour = inColour;  // alpha is the tint's strength
}
