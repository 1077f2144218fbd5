#version 460
// Drawn where one light's stencil count is 0 (lit): adds that light's bit to the shadow mask
// (passes/shadow_mask_bits.h: one power of two in one channel, blended additively).
layout(push_constant) uniform Push {
    vec4 bit;
} push;

layout(location = 0) out vec4 mask;

void main() {
    mask = push.bit;
}
