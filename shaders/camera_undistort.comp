#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_samplerless_texture_functions : require
// Camera upload, second half with undistortion: each output pixel samples the distorted camera
// image at its remap-table position, bilinearly in linear light (decode four texels, then blend).
#include "srgb.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba8) uniform readonly image2D cameraEncoded;
layout(set = 0, binding = 1) uniform texture2D sourcePositions;
layout(set = 0, binding = 2, rgba16f) uniform writeonly image2D cameraLinear;

// Outside the camera image a texel is transparent black: the output says "no camera data here".
vec4 linearTexel(ivec2 texel, ivec2 size) {
    if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, size))) return vec4(0.0);
    vec4 encoded = imageLoad(cameraEncoded, texel);
    return vec4(srgbToLinear(encoded.rgb), encoded.a);
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, imageSize(cameraLinear)))) return;
    ivec2 size = imageSize(cameraEncoded);
    // Clamped one texel beyond the image, where every tap is already outside, so that the float
    // to int conversion below stays in range for positions far outside.
    vec2 source = clamp(texelFetch(sourcePositions, pixel, 0).xy, vec2(-1.0), vec2(size));
    vec2 base = floor(source);
    vec2 weight = source - base;
    ivec2 texel = ivec2(base);
    vec4 top = mix(linearTexel(texel, size), linearTexel(texel + ivec2(1, 0), size), weight.x);
    vec4 bottom = mix(linearTexel(texel + ivec2(0, 1), size), linearTexel(texel + ivec2(1, 1), size), weight.x);
    imageStore(cameraLinear, pixel, mix(top, bottom, weight.y));
}
