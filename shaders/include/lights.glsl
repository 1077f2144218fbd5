// Virtual lights (passes/light_types.h): the irradiance one light gives a surface point with unit
// normal n, unshadowed. Shadows are applied by the caller (the stencil, or a visibility term).
//   point:       E = I max(0, n.l) / d^2 * window(d)
//   spot:        the point light's E times smoothstep(cos outer, cos inner, dot(-l, axis))
//   directional: E = I max(0, n.l), l = -direction
//   window(d) = clamp(1 - (d / range)^4, 0, 1)^2 when range > 0 (reaches exactly 0 at the range, so
//               a light's influence is bounded and its scissor is exact), else 1.
// d^2 is kept from below at 1e-8 m^2 so a surface at the light gives a large, finite value.
struct Light {
    vec4 position;
    vec4 direction;
    vec4 color;
    vec4 cone;
};

const uint kLightPoint = 0u;
const uint kLightSpot = 1u;
const uint kLightDirectional = 2u;

float rangeWindow(float distance, float range) {
    if (range <= 0.0) return 1.0;
    const float q = distance / range;
    const float w = clamp(1.0 - q * q * q * q, 0.0, 1.0);
    return w * w;
}

vec3 lightIrradiance(Light light, vec3 point, vec3 normal) {
    const uint type = uint(light.cone.z);
    if (type == kLightDirectional) {
        return light.color.rgb * max(0.0, dot(normal, -light.direction.xyz));
    }
    const vec3 toLight = light.position.xyz - point;
    const float distance2 = max(dot(toLight, toLight), 1e-8);
    const float distance = sqrt(distance2);
    const vec3 l = toLight / distance;
    float falloff = max(0.0, dot(normal, l)) / distance2 * rangeWindow(distance, light.color.w);
    if (type == kLightSpot) falloff *= smoothstep(light.cone.y, light.cone.x, dot(-l, light.direction.xyz));
    return light.color.rgb * falloff;
}
