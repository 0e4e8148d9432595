// YUV (BT.601, limited range: Y in 16..235) to RGB, the conversion OpenCV's
// cvtColor(COLOR_YUV2BGR_NV21 and friends) uses, so both paths agree.
// Luma below 16 (outside the legal range) reads as black, as in OpenCV's
// 4:2:2 conversions.
vec3 yuvToRgb(float y, float u, float v) {
    float c = 1.164383 * max(y - 16.0 / 255.0, 0.0);
    float d = u - 128.0 / 255.0;
    float e = v - 128.0 / 255.0;
    return clamp(vec3(c + 1.596027 * e, c - 0.391762 * d - 0.812968 * e, c + 2.017232 * d), 0.0, 1.0);
}
