#version 460
#extension GL_GOOGLE_include_directive : require
// Irradiance on a grid of points on a plane from every light in a light buffer, unshadowed, by
// lights.glsl's formulas: what a surface under the lights receives, for tests and benchmarks.
#include "lights.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, std430) readonly buffer Lights {
    Light lights[];
};
layout(set = 0, binding = 1, std430) writeonly buffer Irradiance {
    vec4 irradiance[];  // row-major, rgb
};

layout(push_constant) uniform Push {
    vec4 origin;  // xyz: the grid's corner
    vec4 axisU;   // xyz: the grid's extent along its rows
    vec4 axisV;   // xyz: the grid's extent along its columns
    vec4 normal;  // xyz: unit surface normal
    uint width;
    uint height;
    uint lightCount;
} push;

void main() {
    const uvec2 cell = gl_GlobalInvocationID.xy;
    if (cell.x >= push.width || cell.y >= push.height) return;
    const vec2 uv = (vec2(cell) + 0.5) / vec2(push.width, push.height);
    const vec3 point = push.origin.xyz + uv.x * push.axisU.xyz + uv.y * push.axisV.xyz;
    vec3 sum = vec3(0.0);
    for (uint i = 0u; i < push.lightCount; ++i) sum += lightIrradiance(lights[i], point, push.normal.xyz);
    irradiance[cell.y * push.width + cell.x] = vec4(sum, 1.0);
}
