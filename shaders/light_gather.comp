#version 460
#extension GL_GOOGLE_include_directive : require
// The view's lights gathered in list order (passes/light_shading.h) for the shading pass, which
// reads them as a uniform buffer at the loop counter: a uniform index, so a device that runs many
// pixels per instruction reads each record once, not once per pixel. The record's cone.w (unused
// by the formulas) carries the light's mask slot + 1 (0: unshadowed).
#include "lights.glsl"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Lights {
    Light lights[];
};
layout(set = 0, binding = 1, std430) readonly buffer LightList {
    uint words[];
};
layout(set = 0, binding = 2, std430) writeonly buffer Gathered {
    Light gathered[];
};

layout(push_constant) uniform Push {
    uvec4 counts;  // x: listed lights, y: the word where the list starts
} push;

void main() {
    const uint k = gl_GlobalInvocationID.x;
    if (k >= push.counts.x) return;
    const uint entry = words[push.counts.y + k];
    Light light = lights[entry & 0xffffffu];
    light.cone.w = float(entry >> 24);
    gathered[k] = light;
}
