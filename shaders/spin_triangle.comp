#version 460
// Writes the three vertices of a triangle turned by `angle` about `center`: a stand-in for the
// GPU-animated virtual content (particles, skinned meshes) that later passes draw.
layout(local_size_x = 4) in;
layout(set = 0, binding = 0, std430) writeonly buffer Vertices {
    vec4 position[];
} vertices;

layout(push_constant) uniform Push {
    vec2 center;
    float radius;
    float angle;
} push;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= 3) return;
    float a = push.angle + float(i) * 2.0943951023931953;  // 2 pi / 3
    vertices.position[i] = vec4(push.center + push.radius * vec2(cos(a), sin(a)), 0.5, 1.0);
}
