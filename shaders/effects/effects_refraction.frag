// Transparent, reflective material in front of the camera image
// (te::RefractionRenderer, thesis §6.1.2). The view ray is bent with
// refract(); what it then sees comes from
//  - SCREEN: the camera image copied from the screen, at the point where
//    the refracted ray has travelled uDepth, projected back and clamped
//    inside the image (thesis Figure 36: never sampling outside it), or
//  - CUBE: the environment cube made from the camera image (§3.5).
// Reflection samples the cube along reflect() and is mixed in with the
// exact Fresnel reflectance of a dielectric, which is 0 at index 1.0: an
// object of index 1.0 is then invisible (the Figure 35 failure, fixed).
uniform int uMode;              // 0 screen, 1 cube
uniform sampler2D uScreen;      // copy of the target (te::ScreenCopy)
uniform vec2 uTargetSize;       // its size, px
uniform vec4 uImageRect;        // where the camera image lies: x, y, width, height (GL px)
uniform samplerCube uEnvironment; // OpenGL camera frame
uniform mat4 uProjection;
uniform float uEta;             // n_outside / n_inside
uniform float uDepth;           // screen: distance along the refracted ray
uniform bool uReflection;
uniform float uReflectivity;
uniform vec3 uTint;

in vec3 vViewPosition;
in vec3 vViewNormal;
in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec2 vTexcoord;

out vec4 fragColor;

float fresnelDielectric(vec3 i, vec3 n, float eta) {
    float cosi = clamp(-dot(i, n), 0.0, 1.0);
    float sint2 = eta * eta * (1.0 - cosi * cosi);
    if (sint2 >= 1.0) return 1.0; // total internal reflection
    float cost = sqrt(1.0 - sint2);
    float rs = (eta * cosi - cost) / (eta * cosi + cost);
    float rp = (eta * cost - cosi) / (eta * cost + cosi);
    return 0.5 * (rs * rs + rp * rp);
}

vec3 screenSample(vec3 q) {
    vec4 c = uProjection * vec4(q, 1.0);
    vec2 ndc = c.xy / max(c.w, 1e-6);
    vec2 win = uImageRect.xy + (ndc * 0.5 + 0.5) * uImageRect.zw;
    // Keep the lookup inside the image (and the target): pixel centres.
    vec2 lo = max(uImageRect.xy, vec2(0.0)) + 0.5;
    vec2 hi = min(uImageRect.xy + uImageRect.zw, uTargetSize) - 0.5;
    win = clamp(win, lo, hi);
    return texture(uScreen, win / uTargetSize).rgb;
}

void main() {
    vec3 i = normalize(vViewPosition);
    vec3 n = normalize(vViewNormal);
    if (dot(n, i) > 0.0) n = -n; // the side facing the viewer
    vec3 t = refract(i, n, uEta);
    float f = fresnelDielectric(i, n, uEta);
    vec3 through = vec3(0.0);
    if (dot(t, t) > 0.0) {
        through = uMode == 0 ? screenSample(vViewPosition + t * uDepth)
                             : texture(uEnvironment, t).rgb;
    } else {
        f = 1.0;
    }
    vec3 color = through * uTint;
    if (uReflection) color = mix(color, texture(uEnvironment, reflect(i, n)).rgb, f * uReflectivity);
    fragColor = vec4(color, 1.0);
}
