// The camera frame behind the scene (te::Background, shader path).
// One of FORMAT_RGBA, FORMAT_NV12, FORMAT_I420, FORMAT_YUYV is defined;
// LINEAR picks bilinear sampling (else nearest texels), UNDISTORT samples
// through an undistortion map. Image coordinates: origin at the top-left
// corner of the picture, pixel centres at +0.5.
#include "yuv.glsl"

uniform vec4 uRect;       // where the image lies in the target: x, y, width, height (GL pixels)
uniform vec2 uImageSize;  // image size in pixels
uniform bool uFlipRows;   // plane 0 holds rows bottom-up (the blit path's buffer)
uniform sampler2D uPlane0; // RGBA, or Y
uniform sampler2D uPlane1; // interleaved UV (NV12; NV21 swizzled to UV), or U (I420)
uniform sampler2D uPlane2; // V (I420)
uniform sampler2D uMap;    // undistortion: source pixel (x, y) for each image pixel

out vec4 fragColor;

vec4 fetch(sampler2D s, vec2 q) {
#ifdef LINEAR
    vec2 t = q / vec2(textureSize(s, 0));
    if (uFlipRows) t.y = 1.0 - t.y;
    return texture(s, t);
#else
    ivec2 size = textureSize(s, 0);
    ivec2 p = clamp(ivec2(floor(q)), ivec2(0), size - 1);
    if (uFlipRows) p.y = size.y - 1 - p.y;
    return texelFetch(s, p, 0);
#endif
}

vec3 sampleImage(vec2 q) {
#if defined(FORMAT_RGBA)
    return fetch(uPlane0, q).rgb;
#elif defined(FORMAT_NV12)
    vec2 uv = fetch(uPlane1, q * 0.5).rg;
    return yuvToRgb(fetch(uPlane0, q).r, uv.r, uv.g);
#elif defined(FORMAT_I420)
    return yuvToRgb(fetch(uPlane0, q).r, fetch(uPlane1, q * 0.5).r, fetch(uPlane2, q * 0.5).r);
#elif defined(FORMAT_YUYV)
    // Each texel holds two pixels: Y0 U Y1 V. Chroma is shared, so sample
    // by texel (nearest) and pick the luma of the pixel.
    ivec2 size = textureSize(uPlane0, 0);
    ivec2 p = clamp(ivec2(floor(q)), ivec2(0), ivec2(size.x * 2 - 1, size.y - 1));
    vec4 t = texelFetch(uPlane0, ivec2(p.x / 2, p.y), 0);
    return yuvToRgb((p.x % 2 == 0) ? t.r : t.b, t.g, t.a);
#else
    return vec3(1.0, 0.0, 1.0);
#endif
}

void main() {
    vec2 p = (gl_FragCoord.xy - uRect.xy) / uRect.zw * uImageSize;
    vec2 q = vec2(p.x, uImageSize.y - p.y);
#ifdef UNDISTORT
    ivec2 d = clamp(ivec2(floor(q)), ivec2(0), ivec2(uImageSize) - 1);
    q = texelFetch(uMap, d, 0).xy + 0.5;
    if (any(lessThan(q, vec2(0.0))) || any(greaterThan(q, uImageSize))) {
        fragColor = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
#endif
    fragColor = vec4(sampleImage(q), 1.0);
}
