#version 460
#extension GL_GOOGLE_include_directive : require
// One light's irradiance at the interpolated surface point, times the albedo (added per light); or,
// for the ambient draw, albedo x ambient with the alpha 1 that marks the surface as covered. The
// pipeline's stencil test has already removed the fragments in this light's shadow.
#include "lights.glsl"

layout(set = 0, binding = 0, std430) readonly buffer Lights {
    Light lights[];
};

layout(push_constant) uniform Push {
    mat4 clipFromModel;
    vec4 worldFromModelRows[3];
    vec4 material;
} push;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 0) out vec4 outColor;

void main() {
    if (push.material.w < 0.0) {
        outColor = vec4(push.material.rgb, 1.0);
        return;
    }
    const float length2 = dot(worldNormal, worldNormal);
    // A vertex whose normal is undefined (zero) gets no light rather than a NaN.
    const vec3 n = length2 > 1e-20 ? worldNormal * inversesqrt(length2) : vec3(0.0);
    const vec3 irradiance = lightIrradiance(lights[uint(push.material.w)], worldPosition, n);
    outColor = vec4(push.material.rgb * irradiance, 0.0);
}
