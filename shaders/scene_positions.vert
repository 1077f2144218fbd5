#version 460
#extension GL_GOOGLE_include_directive : require
// Depth-only scene geometry (the phantoms): vec4 model positions through the mesh's world-from-model
// (a scene constant) and the view's clip-from-world from the frame's camera state.
#define CAMERA_STATE_BINDING 0
#include "camera_state.glsl"

layout(location = 0) in vec4 position;

layout(push_constant) uniform Push {
    mat4 worldFromModel;
} push;

void main() {
    gl_Position = clipFromWorldOrHidden(push.worldFromModel * position);
}
