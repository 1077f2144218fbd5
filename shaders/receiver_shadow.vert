#version 460
// The phantom shadow of a virtual object on a real surface (a receiver baked by phantom-bake):
// per vertex, the ratio of the receiver's irradiance with the object to without it under the
// current probe, clamped to [0, 1]; the fragment stage multiplies the camera pixels by it.
#extension GL_GOOGLE_include_directive : require
#define CAMERA_STATE_BINDING 2
#include "camera_state.glsl"

layout(location = 0) in vec4 position;

layout(set = 0, binding = 0, std430) readonly buffer Receiver {
    float receiver[];  // per vertex: uniform-light ratio, transfer with the object, transfer without
};
layout(set = 0, binding = 1, std430) readonly buffer Lighting {
    vec4 lighting[];
};

layout(push_constant) uniform Push {
    mat4 worldFromModel;
    uint bands;
    uint coefficients;  // baked coefficients per transfer vector
} push;

layout(location = 0) out vec3 ratio;

void main() {
    gl_Position = clipFromWorldOrHidden(push.worldFromModel * position);
    // The receiver is itself in the phantoms' depth, drawn by another shader; nothing makes the two
    // round alike, so pull it towards the camera by 2e-6 in depth (about 30 float steps near 1, or
    // 0.1 mm at 1 m with a 2 cm near plane) before the LESS_OR_EQUAL test.
    gl_Position.z -= 2e-6 * gl_Position.w;
    gl_PointSize = 1.0;
    const uint base = uint(gl_VertexIndex) * (1u + 2u * push.coefficients);
    vec3 shadowed = vec3(0.0), open = vec3(0.0);
    for (uint i = 0; i < push.bands * push.bands; ++i) {
        shadowed += receiver[base + 1u + i] * lighting[i].rgb;
        open += receiver[base + 1u + push.coefficients + i] * lighting[i].rgb;
    }
    const vec3 uniformRatio = vec3(receiver[base]);
    ratio = clamp(mix(uniformRatio, shadowed / max(open, vec3(1e-20)), greaterThan(open, vec3(0.0))), 0.0, 1.0);
}
