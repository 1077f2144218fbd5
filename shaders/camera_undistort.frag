#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_samplerless_texture_functions : require
// Camera undistortion: each output pixel samples the distorted camera image at its remap-table
// position; in stereo each eye its own image layer through its own table layer. The camera view is
// sRGB, so the sampler decodes each texel to linear before the bilinear blend (interpolating
// encoded values would darken edges), and its transparent-black border makes a position outside
// the image read (0, 0, 0, 0).
#include "view_images.glsl"

layout(set = 0, binding = 0) uniform ViewSampler camera;
layout(set = 0, binding = 1) uniform ViewTexture sourcePositions;

layout(location = 0) out vec4 outColor;

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
    // OpenCV pixel coordinates put texel centres on integers; the sampler puts them on halves.
    const vec2 source = VIEW_TEXEL(sourcePositions, pixel).xy + 0.5;
    outColor = viewTextureLod(camera, source / viewTextureSize(camera));
}
