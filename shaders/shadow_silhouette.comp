#version 460
// Shadow-volume geometry for one (light, occluder) pair, as homogeneous world positions ready for
// the stencil pass's projection. Every triangle not edge-on to the light bounds its own closed
// volume: the triangle wound to face the light (near cap), the triangle sent to infinity (far cap,
// w = 0) and one quad per edge. Quads of neighbouring triangles cancel where their light-facing
// windings run the edge in opposite directions, so an edge is extruded |m| times, m being the sum of
// its faces' directions along it: zero inside a smooth lit or dark region, two at a silhouette of a
// closed mesh, one at a boundary edge. The counts stay right for open and non-manifold meshes.
// Threads [0, triangleCount) write caps (z-fail only), the rest one edge each.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Positions { vec4 position[]; } positions;
layout(set = 0, binding = 1, std430) readonly buffer Indices { uint index[]; } indices;
layout(set = 0, binding = 2, std430) readonly buffer Edges { uvec4 edge[]; } edges;  // a, b, first face, face count
layout(set = 0, binding = 3, std430) readonly buffer EdgeFaces { uint face[]; } edgeFaces;
layout(set = 0, binding = 4, std430) writeonly buffer Volume { vec4 vertex[]; } volume;
layout(set = 0, binding = 5, std430) buffer Draw {
    uint vertexCount;
    uint instanceCount;
    uint firstVertex;
    uint firstInstance;
} draw;

layout(push_constant) uniform Push {
    mat4 worldFromModel;
    vec4 light;  // (position, 1) or (direction of travel, 0)
    uint triangleCount;
    uint edgeCount;
    uint caps;
    uint capacity;  // vertices the volume buffer holds
} push;

// Room for n vertices, or ~0u when the buffer is full: the count never passes the capacity, so the
// indirect draw never reads past what was written (a compare-and-swap loop, not a bare atomicAdd).
uint allocate(uint n) {
    uint used = draw.vertexCount;
    while (used + n <= push.capacity) {
        uint seen = atomicCompSwap(draw.vertexCount, used, used + n);
        if (seen == used) return used;
        used = seen;
    }
    return ~0u;
}

vec3 worldPosition(uint vertex) {
    precise vec4 p = push.worldFromModel * vec4(positions.position[vertex].xyz, 1.0);
    return p.xyz;
}

// The one facing test both kinds of thread use, so that a triangle's caps and its edges agree:
// > 0 faces the light, < 0 faces away, 0 edge-on (it bounds no volume).
float facing(uint triangle) {
    vec3 p0 = worldPosition(indices.index[3 * triangle]);
    vec3 p1 = worldPosition(indices.index[3 * triangle + 1]);
    vec3 p2 = worldPosition(indices.index[3 * triangle + 2]);
    precise vec3 toLight = push.light.w != 0.0 ? push.light.xyz - p0 : -push.light.xyz;
    precise float f = dot(cross(p1 - p0, p2 - p0), toLight);
    return f;
}

vec4 atInfinity(vec3 p) {
    return vec4(push.light.w != 0.0 ? p - push.light.xyz : push.light.xyz, 0.0);
}

void writeCaps(uint triangle) {
    float f = facing(triangle);
    if (f == 0.0) return;
    uint i0 = indices.index[3 * triangle];
    uint i1 = indices.index[3 * triangle + 1];
    uint i2 = indices.index[3 * triangle + 2];
    if (f < 0.0) {
        uint swap = i1;
        i1 = i2;
        i2 = swap;
    }
    vec3 p0 = worldPosition(i0), p1 = worldPosition(i1), p2 = worldPosition(i2);
    uint base = allocate(6u);
    if (base == ~0u) return;
    volume.vertex[base + 0] = vec4(p0, 1.0);
    volume.vertex[base + 1] = vec4(p1, 1.0);
    volume.vertex[base + 2] = vec4(p2, 1.0);
    volume.vertex[base + 3] = atInfinity(p0);
    volume.vertex[base + 4] = atInfinity(p2);
    volume.vertex[base + 5] = atInfinity(p1);
}

void writeEdge(uint e) {
    uvec4 edge = edges.edge[e];
    int m = 0;
    for (uint k = 0; k < edge.w; ++k) {
        uint triangle = edgeFaces.face[edge.z + k];
        float f = facing(triangle);
        if (f == 0.0) continue;
        int wound = -1;  // the stored winding runs the edge from b to a unless found from a to b
        for (uint c = 0; c < 3; ++c) {
            if (indices.index[3 * triangle + c] == edge.x && indices.index[3 * triangle + (c + 1) % 3] == edge.y) wound = 1;
        }
        m += f > 0.0 ? wound : -wound;
    }
    if (m == 0) return;
    // The quad of the edge run from `from` to `to` by the light-facing winding, wound outwards.
    vec3 from = worldPosition(m > 0 ? edge.x : edge.y);
    vec3 to = worldPosition(m > 0 ? edge.y : edge.x);
    vec4 nearFrom = vec4(from, 1.0), nearTo = vec4(to, 1.0);
    vec4 farFrom = atInfinity(from), farTo = atInfinity(to);
    uint copies = uint(abs(m));
    uint base = allocate(6u * copies);
    if (base == ~0u) return;
    for (uint c = 0; c < copies; ++c) {
        uint v = base + 6u * c;
        volume.vertex[v + 0] = nearTo;
        volume.vertex[v + 1] = nearFrom;
        volume.vertex[v + 2] = farFrom;
        volume.vertex[v + 3] = nearTo;
        volume.vertex[v + 4] = farFrom;
        volume.vertex[v + 5] = farTo;
    }
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < push.triangleCount) {
        if (push.caps != 0u) writeCaps(i);
    } else if (i - push.triangleCount < push.edgeCount) {
        writeEdge(i - push.triangleCount);
    }
}
