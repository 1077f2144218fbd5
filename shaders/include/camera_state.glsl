// The frame's camera state (passes/camera_state.h): per view its matrices, picked by gl_ViewIndex
// (0 without multiview), and the frame's visibility. The includer defines CAMERA_STATE_BINDING.
#extension GL_EXT_multiview : require

struct ViewState {
    mat4 viewFromWorld;
    mat4 clipFromView;
    mat4 clipFromWorld;
    vec4 position;
};

layout(set = 0, binding = CAMERA_STATE_BINDING, std430) readonly buffer CameraState {
    ViewState views[2];
    vec4 clock;
    uvec4 flags;  // x: virtual content visible; y: tracked 0, held 1, lost 2; z: views; w: pose sequence
} camera;

ViewState thisView() {
    return camera.views[gl_ViewIndex];
}

bool virtualContentVisible() {
    return camera.flags.x != 0u;
}

// Where a vertex of hidden content goes: outside every clip plane, so its triangles draw nothing.
const vec4 kHiddenPosition = vec4(2.0, 2.0, 2.0, 1.0);

vec4 clipFromWorldOrHidden(vec4 world) {
    return virtualContentVisible() ? thisView().clipFromWorld * world : kHiddenPosition;
}
