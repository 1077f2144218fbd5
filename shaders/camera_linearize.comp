#version 460
#extension GL_GOOGLE_include_directive : require
// Camera upload, second half: the 8-bit sRGB camera frame becomes linear half float, the
// precision every lighting pass works in.
#include "srgb.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba8) uniform readonly image2D cameraEncoded;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D cameraLinear;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, imageSize(cameraLinear)))) return;
    vec4 encoded = imageLoad(cameraEncoded, pixel);
    imageStore(cameraLinear, pixel, vec4(srgbToLinear(encoded.rgb), encoded.a));
}
