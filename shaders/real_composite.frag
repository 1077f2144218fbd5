#version 460
// The paper's compositing of real pixels (docs/lights.md). D: the linear camera pixel; S: the
// virtual lights at the phantom surface in this pixel, clamped to [0, 1]; alpha of S marks phantom
// coverage, alpha of the objects' image marks a virtual object, which is drawn over everything.
//   brighten:        C = D + D S on phantoms, D elsewhere
//   darken/restore:  C = D (F + (1 - F) S) on phantoms, F D elsewhere
layout(set = 0, binding = 0) uniform sampler2D cameraLinear;
layout(set = 0, binding = 1) uniform sampler2D phantomLight;
layout(set = 0, binding = 2) uniform sampler2D objectColor;

layout(push_constant) uniform Push {
    vec4 mode;  // x: 0 brighten, 1 darken/restore; y: F
} push;

layout(location = 0) out vec4 outColor;

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
    const vec4 object = texelFetch(objectColor, pixel, 0);
    if (object.a > 0.0) {
        outColor = vec4(object.rgb, 1.0);
        return;
    }
    const vec3 d = texelFetch(cameraLinear, pixel, 0).rgb;
    const vec4 s = texelFetch(phantomLight, pixel, 0);
    const bool phantom = s.a > 0.0;
    const vec3 light = clamp(s.rgb, 0.0, 1.0);
    const float f = push.mode.y;
    vec3 c;
    if (push.mode.x < 0.5) {
        c = phantom ? d + d * light : d;
    } else {
        c = phantom ? d * (f + (1.0 - f) * light) : f * d;
    }
    outColor = vec4(c, 1.0);
}
