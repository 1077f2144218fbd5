#version 460
// Transforms vec4 positions by one matrix: the vertex stage of flat-coloured geometry (virtual
// triangles, stencil-volume boxes, phantom depth).
layout(location = 0) in vec4 position;

layout(push_constant) uniform Push {
    mat4 transform;
    vec4 color;
} push;

void main() {
    gl_Position = push.transform * position;
}
