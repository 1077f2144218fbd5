#version 460
// The surface the shading pass lights in this pixel (passes/lit_surfaces.h), written once per frame
// for the nearest phantom or virtual object: world position with the surface kind, the unit world
// normal; and zero into the shadow mask, which the shadow passes then fill.
layout(push_constant) uniform Push {
    vec4 worldFromModelRows[3];
    vec4 material;  // w: kind (1 phantom, 2 + k virtual object k)
} push;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outMask;

void main() {
    const float length2 = dot(worldNormal, worldNormal);
    // A vertex whose normal is undefined (zero) gets no light rather than a NaN.
    const vec3 n = length2 > 1e-20 ? worldNormal * inversesqrt(length2) : vec3(0.0);
    outPosition = vec4(worldPosition, push.material.w);
    outNormal = vec4(n, 0.0);
    outMask = vec4(0.0);
}
