#version 460
#extension GL_GOOGLE_include_directive : require
// The frame, S and the object colour (shaders/include/light_shading.glsl), for the checks that
// read the lighting before the composite.
#define WRITE_INTERMEDIATES
#include "light_shading.glsl"
