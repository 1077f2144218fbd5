// The one shading pass of the mixed-reality lighting (passes/light_shading.h, docs/lights.md): per
// pixel, the nearest surface from passes/lit_surfaces, every light of the view's culled list with
// its shadow-mask bit, and the composite over the linear camera pixel D:
//   phantom:         S = clamp(sum_i E_i vis_i, 0, 1); brighten C = D + D S, darken/restore
//                    C = D (F + (1 - F) S)
//   virtual object:  C = albedo (ambient + sum_i E_i vis_i), or C = D + albedo sum_i E_i vis_i
//                    where the object's environment light (its SH transfer) is drawn into D
//   nothing:         C = D (brighten), F D (darken/restore)
//   hidden (the camera state's tracking is lost): C = D everywhere
// The includer defines WRITE_INTERMEDIATES to also write S (before the clamp, alpha 1 on phantoms)
// and the object colour (alpha 1 on objects) for the conformance checks.
#include "lights.glsl"
#define CAMERA_STATE_BINDING 6
#include "camera_state.glsl"
#include "view_images.glsl"

const uint kMaxShadedLights = 256u;  // 16 KiB, the uniform buffer range every device allows

layout(set = 0, binding = 0) uniform ViewSampler cameraLinear;
layout(set = 0, binding = 1) uniform ViewSampler surfacePosition;
layout(set = 0, binding = 2) uniform ViewSampler surfaceNormal;
layout(set = 0, binding = 3) uniform ViewSampler shadowMask;
// The listed lights in list order (light_gather.comp), cone.w: the mask slot + 1 (0: unshadowed).
layout(set = 0, binding = 4, std140) uniform GatheredLights {
    Light lights[kMaxShadedLights];
};
// Words: per virtual object its albedo (3 floats' bits) and 1 where its environment light is in
// D (else 0: the ambient stands for it), then the light list.
layout(set = 0, binding = 5, std430) readonly buffer LightList {
    uint words[];
};

layout(push_constant) uniform Push {
    vec4 mode;      // x: 0 brighten, 1 darken/restore; y: F
    vec4 ambient;   // rgb: the objects' ambient irradiance / pi
    uvec4 counts;   // x: listed lights
} push;

const uint kBitsPerChannel = 11u;

layout(location = 0) out vec4 outColor;
#ifdef WRITE_INTERMEDIATES
layout(location = 1) out vec4 outPhantomLight;
layout(location = 2) out vec4 outObjectColor;
#endif

vec3 litIrradiance(vec3 point, vec3 normal, uvec4 maskBits) {
    vec3 sum = vec3(0.0);
    for (uint k = 0u; k < push.counts.x; ++k) {
        const Light light = lights[k];
        const uint slot = uint(light.cone.w);
        if (slot != 0u) {
            const uint s = slot - 1u;
            if (((maskBits[s / kBitsPerChannel] >> (s % kBitsPerChannel)) & 1u) == 0u) continue;
        }
        // Beyond its range a light's window is exactly 0: skipping it changes nothing.
        const vec3 toLight = light.position.xyz - point;
        if (light.color.w > 0.0 && uint(light.cone.z) != kLightDirectional &&
            dot(toLight, toLight) >= light.color.w * light.color.w) continue;
        sum += lightIrradiance(light, point, normal);
    }
    return sum;
}

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
    const vec3 d = VIEW_TEXEL(cameraLinear, pixel).rgb;
    const vec4 surface = VIEW_TEXEL(surfacePosition, pixel);
    const float f = push.mode.y;
    const bool brighten = push.mode.x < 0.5;
    const uint kind = uint(surface.w + 0.5);
#ifdef WRITE_INTERMEDIATES
    outPhantomLight = vec4(0.0);
    outObjectColor = vec4(0.0);
#endif
    if (!virtualContentVisible()) {
        outColor = vec4(d, 1.0);
        return;
    }
    if (kind == 0u) {
        outColor = vec4(brighten ? d : f * d, 1.0);
        return;
    }
    const vec3 n = VIEW_TEXEL(surfaceNormal, pixel).xyz;
    const uvec4 maskBits = uvec4(VIEW_TEXEL(shadowMask, pixel));
    const vec3 sum = litIrradiance(surface.xyz, n, maskBits);
    if (kind >= 2u) {
        const uint a = 4u * (kind - 2u);
        const vec3 albedo = uintBitsToFloat(uvec3(words[a], words[a + 1u], words[a + 2u]));
        const vec3 object = words[a + 3u] != 0u ? d + albedo * sum : albedo * (push.ambient.rgb + sum);
        outColor = vec4(object, 1.0);
#ifdef WRITE_INTERMEDIATES
        outObjectColor = vec4(object, 1.0);
#endif
        return;
    }
    const vec3 s = clamp(sum, 0.0, 1.0);
    outColor = vec4(brighten ? d + d * s : d * (f + (1.0 - f) * s), 1.0);
#ifdef WRITE_INTERMEDIATES
    outPhantomLight = vec4(sum, 1.0);
#endif
}
