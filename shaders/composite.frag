#version 460
// The real world behind everything virtual: the linear camera image, written to an sRGB target
// (the hardware encodes on store, so no 8-bit step sits inside the lighting math).
layout(set = 0, binding = 0) uniform sampler2D cameraLinear;

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(texture(cameraLinear, uv).rgb, 1.0);
}
