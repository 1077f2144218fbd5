#version 460
// Fills an image with a pattern that depends on the pixel and a seed, so a test can tell two
// images' contents apart exactly.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba8ui) uniform writeonly uimage2D target;

layout(push_constant) uniform Push {
    uint seed;
} push;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, imageSize(target)))) return;
    uvec2 p = uvec2(pixel);
    imageStore(target, pixel, uvec4(p.x & 255u, p.y & 255u, push.seed & 255u, (p.x * 7u + p.y * 13u + push.seed) & 255u));
}
