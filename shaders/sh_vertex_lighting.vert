#version 460
#extension GL_GOOGLE_include_directive : require
// Environment lighting of virtual objects (precomputed radiance transfer): each vertex's
// irradiance is the dot product of its baked transfer vector with the probe's SH coefficients,
// per channel, evaluated here in the vertex stage. `bands` may be below the baked order (a
// speed/accuracy knob): only the first bands^2 coefficients are used.
#include "constants.glsl"
#define CAMERA_STATE_BINDING 2
#include "camera_state.glsl"

layout(location = 0) in vec4 position;

layout(set = 0, binding = 0, std430) readonly buffer Transfer {
    float transfer[];
};
layout(set = 0, binding = 1, std430) readonly buffer Lighting {
    vec4 lighting[];  // rgb per coefficient
};

layout(push_constant) uniform Push {
    mat4 worldFromModel;
    vec4 albedo;
    uint bands;
    uint stride;  // floats per vertex in the transfer buffer
} push;

layout(location = 0) out vec3 radiance;

void main() {
    gl_Position = clipFromWorldOrHidden(push.worldFromModel * position);
    gl_PointSize = 1.0;
    vec3 irradiance = vec3(0.0);
    const uint base = uint(gl_VertexIndex) * push.stride;
    for (uint i = 0; i < push.bands * push.bands; ++i) {
        irradiance += transfer[base + i] * lighting[i].rgb;
    }
    radiance = max(irradiance, vec3(0.0)) * push.albedo.rgb / kPi;
}
