#version 460
#extension GL_GOOGLE_include_directive : require
// Shadow-volume vertices (world space, w 0 at infinity) through the view's clip-from-world from the
// frame's camera state; hidden with the rest of the virtual content.
#define CAMERA_STATE_BINDING 0
#include "camera_state.glsl"

layout(location = 0) in vec4 position;

void main() {
    gl_Position = virtualContentVisible() ? thisView().clipFromWorld * position : kHiddenPosition;
}
