#version 460
#extension GL_GOOGLE_include_directive : require
// The frame only (shaders/include/light_shading.glsl).
#include "light_shading.glsl"
