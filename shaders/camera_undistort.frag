#version 460
#extension GL_EXT_samplerless_texture_functions : require
// Camera undistortion: each output pixel samples the distorted camera image at its remap-table
// position. The camera view is sRGB, so the sampler decodes each texel to linear before the
// bilinear blend (interpolating encoded values would darken edges), and its transparent-black
// border makes a position outside the image read (0, 0, 0, 0).
layout(set = 0, binding = 0) uniform sampler2D camera;
layout(set = 0, binding = 1) uniform texture2D sourcePositions;

layout(location = 0) out vec4 outColor;

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
    // OpenCV pixel coordinates put texel centres on integers; the sampler puts them on halves.
    const vec2 source = texelFetch(sourcePositions, pixel, 0).xy + 0.5;
    outColor = textureLod(camera, source / vec2(textureSize(camera, 0)), 0.0);
}
