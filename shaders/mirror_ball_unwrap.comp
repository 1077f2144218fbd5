#version 460
#extension GL_GOOGLE_include_directive : require
// A probe from the live camera (issue 13, point 3): the pixels of a mirror ball at a known place in
// the tracked world unwrapped into a centred lat-long probe (engine/sh/probe.h's LatLongPixels::
// Centred, in the probe frame of engine/sh/conventions.h turned into the world by worldFromProbe).
//
// For the lat-long texel looking towards d (world), the ball point that reflects d into the camera
// has the normal n halfway between d and the direction v from that point to the camera. v depends
// on the point, so n is found by the fixed point n <- normalize(d + v(B + r n)), which contracts by
// about r / |C - B| per step: 8 steps are exact to float for a ball more than 3 radii away. Near the
// rim (n more than maxRimAngle from v) the ball's image is a thin, blurred ring; those directions,
// almost straight behind the ball, take the colour at maxRimAngle instead.
// The camera image is sampled through its sRGB view (decoded to linear) and scaled by the exposure
// compensation; the pose comes from the frame's camera state, so the late-latched pose is used.
#include "constants.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D cameraImage;
// camera_state.glsl's block; that header's view picking needs multiview, which compute lacks.
struct ViewState {
    mat4 viewFromWorld;
    mat4 clipFromView;
    mat4 clipFromWorld;
    vec4 position;
};
layout(set = 0, binding = 1, std430) readonly buffer CameraState {
    ViewState views[2];
} camera;
layout(set = 0, binding = 2, rgba32f) writeonly uniform image2D probe;

layout(push_constant) uniform Push {
    vec4 ball;              // world centre, radius
    vec4 worldFromProbe[3]; // columns of the rotation, xyz
    uint width;
    uint height;
    float exposure;         // linear camera value times this is radiance
    float maxRimAngle;      // radians between the normal and the view direction
} push;

void main() {
    const uvec2 texel = gl_GlobalInvocationID.xy;
    if (texel.x >= push.width || texel.y >= push.height) return;
    const float longitude = kPi - 2.0 * kPi * (float(texel.x) + 0.5) / float(push.width);
    const float latitude = 0.5 * kPi - kPi * (float(texel.y) + 0.5) / float(push.height);
    const vec3 local = vec3(sin(longitude) * cos(latitude), sin(latitude), cos(longitude) * cos(latitude));
    const vec3 d = mat3(push.worldFromProbe[0].xyz, push.worldFromProbe[1].xyz, push.worldFromProbe[2].xyz) * local;

    const vec3 centre = push.ball.xyz, eye = camera.views[0].position.xyz;
    const float radius = push.ball.w;
    const vec3 towardsEye = normalize(eye - centre);
    vec3 n = towardsEye;
    for (int step = 0; step < 8; ++step) {
        const vec3 halfway = d + normalize(eye - (centre + radius * n));
        n = dot(halfway, halfway) > 1e-12 ? normalize(halfway) : n;
    }
    const float cosLimit = cos(push.maxRimAngle);
    if (dot(n, towardsEye) < cosLimit) {
        const vec3 across = n - dot(n, towardsEye) * towardsEye;
        const vec3 side = dot(across, across) > 1e-12 ? normalize(across) : normalize(cross(towardsEye, vec3(0.577, 0.577, 0.577)));
        n = cosLimit * towardsEye + sin(push.maxRimAngle) * side;
    }
    const vec4 clip = camera.views[0].clipFromWorld * vec4(centre + radius * n, 1.0);
    const vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    const vec3 radiance = textureLod(cameraImage, uv, 0.0).rgb * push.exposure;
    imageStore(probe, ivec2(texel), vec4(radiance, 1.0));
}
