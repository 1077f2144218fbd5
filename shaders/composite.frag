#version 460
#extension GL_GOOGLE_include_directive : require
// The real world behind everything virtual: the linear camera image (its view's layer in stereo),
// written to an sRGB target (the hardware encodes on store, so no 8-bit step sits inside the
// lighting math).
#include "view_images.glsl"

layout(set = 0, binding = 0) uniform ViewSampler cameraLinear;

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(viewTextureLod(cameraLinear, uv).rgb, 1.0);
}
