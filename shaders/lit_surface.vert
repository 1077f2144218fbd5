#version 460
// Phantoms and virtual objects drawn once for lighting (passes/lit_surfaces.h): world position and
// world normal per vertex, interpolated for the fragment; the shadow volumes are depth tested
// against the depth this draw leaves. The view's clip-from-world comes from the camera state.
#extension GL_GOOGLE_include_directive : require
#define CAMERA_STATE_BINDING 0
#include "camera_state.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

layout(push_constant) uniform Push {
    vec4 worldFromModelRows[3];
    vec4 material;  // w: surface kind
} push;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;

void main() {
    const vec4 model = vec4(position, 1.0);
    worldPosition = vec3(dot(push.worldFromModelRows[0], model), dot(push.worldFromModelRows[1], model),
                         dot(push.worldFromModelRows[2], model));
    // mat3 of the rows is the transpose of the linear part; its inverse is the normal matrix (the
    // inverse transpose), right for non-uniform scale too.
    const mat3 transposed = mat3(push.worldFromModelRows[0].xyz, push.worldFromModelRows[1].xyz,
                                 push.worldFromModelRows[2].xyz);
    worldNormal = inverse(transposed) * normal;
    gl_Position = clipFromWorldOrHidden(vec4(worldPosition, 1.0));
}
