#version 460
// Two triangles that cover the viewport exactly (passes/fullscreen_draw.h); uv runs 0..1 across it.
layout(location = 0) out vec2 uv;

const vec2 kCorners[6] = vec2[](vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(0.0, 1.0),
                                vec2(0.0, 1.0), vec2(1.0, 0.0), vec2(1.0, 1.0));

void main() {
    uv = kCorners[gl_VertexIndex];
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
