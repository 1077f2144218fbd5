// Images with one layer per view (stereo: layer 0 the left eye, layer 1 the right). The multiview
// build of a shader (PHANTOM_MULTIVIEW, shaders/CMakeLists.txt) runs inside a multiview rendering
// pass and reads the layer of its own view, gl_ViewIndex; the single-view build reads a 2D image.
// Declare such an image as `uniform ViewSampler name` (or `ViewTexture`, read without a sampler
// where GL_EXT_samplerless_texture_functions is on) and read it through VIEW_TEXEL and these functions.
#extension GL_EXT_multiview : require

#ifdef PHANTOM_MULTIVIEW
#define ViewSampler sampler2DArray
#define ViewTexture texture2DArray
#define VIEW_TEXEL(image, pixel) texelFetch(image, ivec3(pixel, gl_ViewIndex), 0)

vec4 viewTextureLod(sampler2DArray image, vec2 uv) {
    return textureLod(image, vec3(uv, float(gl_ViewIndex)), 0.0);
}
vec2 viewTextureSize(sampler2DArray image) {
    return vec2(textureSize(image, 0).xy);
}
#else
#define ViewSampler sampler2D
#define ViewTexture texture2D
#define VIEW_TEXEL(image, pixel) texelFetch(image, pixel, 0)

vec4 viewTextureLod(sampler2D image, vec2 uv) {
    return textureLod(image, uv, 0.0);
}
vec2 viewTextureSize(sampler2D image) {
    return vec2(textureSize(image, 0));
}
#endif
