#version 460
#extension GL_GOOGLE_include_directive : require
// Virtual fire, step 3: a fire's group lights, simulated in the fire's own frame (flames along +y),
// placed into the scene's light buffer at the fire's slot, positions moved into the world.
#include "lights.glsl"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer FireLights {
    Light fireLights[];
};
layout(set = 0, binding = 1, std430) buffer SceneLights {
    Light sceneLights[];
};

layout(push_constant) uniform Push {
    mat4 worldFromFire;
    uint count;
    uint first;  // the fire's first record in the scene's buffer
} push;

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= push.count) return;
    Light light = fireLights[i];
    light.position = vec4((push.worldFromFire * vec4(light.position.xyz, 1.0)).xyz, light.position.w);
    sceneLights[push.first + i] = light;
}
