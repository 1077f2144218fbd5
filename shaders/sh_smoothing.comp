#version 460
// A live probe's coefficients smoothed in time (issue 13, point 3): an exponential moving average,
// smoothed += alpha (measured - smoothed) every frame with alpha = 1 - exp(-1 / tau), tau the time
// constant in frames (passes/sh_smoothing.h). The newest measurement is kept in the state so that
// frames between measurements (every N frames) keep approaching it; the first measurement is taken
// as it is, so a run does not start dark.
layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer Measured {
    vec4 measured[];
};
layout(set = 0, binding = 1, std430) buffer State {
    vec4 target[64];
    vec4 smoothed[64];
    uvec4 flags;  // x: 1 once a measurement was taken
} state;
layout(set = 0, binding = 2, std430) writeonly buffer Smoothed {
    vec4 lighting[];
};

layout(push_constant) uniform Push {
    uint count;
    uint fresh;  // 1: `measured` holds this frame's measurement
    float alpha;
} push;

void main() {
    const uint c = gl_LocalInvocationID.x;
    const bool first = state.flags.x == 0u;
    barrier();  // every invocation has read the flag before the first one sets it
    if (c < push.count) {
        if (push.fresh != 0u) state.target[c] = measured[c];
        if (push.fresh != 0u && first) {
            state.smoothed[c] = state.target[c];
        } else if (!first) {
            state.smoothed[c] += push.alpha * (state.target[c] - state.smoothed[c]);
        }
        lighting[c] = state.smoothed[c];
    }
    if (c == 0 && push.fresh != 0u) state.flags.x = 1u;
}
