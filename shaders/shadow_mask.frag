#version 460
// Drawn where the stencil test found no shadow volume around the pixel: lit.
layout(location = 0) out vec4 lit;

void main() {
    lit = vec4(1.0);
}
