#version 460
// Each object's SH light this frame (issue 13, point 4): the live probe's coefficients turned into
// the object's model frame by its SH rotation matrix, scaled by the live probe's blend weight at
// the object's position, plus the already-turned file probes' share:
//   lighting[c] = weight * sum_k rotation[c][k] live[k] + fixed[c].
// One workgroup, an invocation per coefficient.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer Live {
    vec4 live[];
};
layout(set = 0, binding = 1, std430) readonly buffer Placement {
    float rotation[64 * 64];  // row-major, count x count used
    vec4 fixedShare[64];
    vec4 weight;              // x
} placement;
layout(set = 0, binding = 2, std430) writeonly buffer Lighting {
    vec4 lighting[];
};

layout(push_constant) uniform Push {
    uint count;
} push;

void main() {
    const uint c = gl_LocalInvocationID.x;
    if (c >= push.count) return;
    vec3 turned = vec3(0.0);
    for (uint k = 0; k < push.count; ++k) turned += placement.rotation[c * push.count + k] * live[k].rgb;
    lighting[c] = vec4(placement.weight.x * turned + placement.fixedShare[c].rgb, 0.0);
}
