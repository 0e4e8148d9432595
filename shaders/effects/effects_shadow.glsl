// Shadow lookup shared by the lit material and the shadow catcher; the
// uniforms are set by te::ShadowMap::apply(). World coordinates as in
// effects_lit.vert.
uniform bool uShadowEnabled;
uniform sampler2D uShadowMap;       // linear light depth, 0..1 (nearest filtering)
uniform mat4 uLightView;            // world -> light view (looking down -z)
uniform mat4 uLightProjection;
uniform vec2 uLightDepthRange;      // near, far along the light's view axis
uniform bool uLightPerspective;     // spot light
uniform vec3 uLightPosition;        // spot: world position
uniform vec3 uLightToward;          // directional: towards the light (unit); spot: its axis, towards the light
uniform float uSpotCos;             // spot: cosine of the cone's half-angle
uniform float uTexelWorld;          // world size of a texel (spot: at distance 1)
uniform int uShadowFilter;          // 0 none, 1 pcf, 2 poisson
uniform int uPcfRadius;
uniform int uPoissonCount;
uniform vec2 uPoissonDisk[64];
uniform float uPoissonRadius;       // world units (m): the width of the soft edge
uniform bool uPoissonRotate;
uniform vec3 uShadowBias;           // constant, slope, normal offset; texels

vec3 shadowTowardLight(vec3 p) {
    return uLightPerspective ? normalize(uLightPosition - p) : uLightToward;
}

// A texel still at the cleared depth (1) holds no caster: it never shadows,
// whatever a receiver beyond the far plane compares with it.
float shadowCompare(vec2 uv, float reference) {
    return texture(uShadowMap, uv).r < min(reference, 0.99999) ? 1.0 : 0.0;
}

// How much of the light is blocked at world point p with normal n: 0 = lit,
// 1 = fully in shadow. Outside the light's frustum (or the spot's cone)
// nothing casts a shadow, so 0.
float shadowAmount(vec3 p, vec3 normal) {
    vec3 l = shadowTowardLight(p);
    vec3 n = normalize(normal);
    float cosT = dot(n, l);
    if (cosT < 0.0) { n = -n; cosT = -cosT; } // two-sided receivers
    float sinT = sqrt(max(1.0 - cosT * cosT, 0.0));
    float tanT = min(sinT / max(cosT, 1e-3), 8.0);
    vec4 v0 = uLightView * vec4(p, 1.0);
    float texel = uTexelWorld * (uLightPerspective ? max(-v0.z, 1e-4) : 1.0);
    // Normal offset grows with the slope: where acne comes from.
    vec4 v = uLightView * vec4(p + n * (uShadowBias.z * texel * sinT), 1.0);
    vec4 c = uLightProjection * v;
    float range = uLightDepthRange.y - uLightDepthRange.x;
    vec3 lc = vec3(c.xy / max(c.w, 1e-6) * 0.5 + 0.5, (-v.z - uLightDepthRange.x) / range);
    // Receiver-plane depth bias: how depth changes across the shadow map on
    // this surface, so taps far from the centre compare against the
    // receiver's own depth there (derivatives before any branch).
    vec3 ddx = dFdx(lc), ddy = dFdy(lc);
    float det = ddx.x * ddy.y - ddx.y * ddy.x;
    vec2 slope = abs(det) > 1e-12
        ? vec2(ddy.y * ddx.z - ddx.y * ddy.z, ddx.x * ddy.z - ddy.x * ddx.z) / det
        : vec2(0.0);

    if (!uShadowEnabled) return 0.0;
    if (uLightPerspective && dot(l, uLightToward) < uSpotCos) return 0.0;
    if (c.w <= 0.0) return 0.0;
    vec2 uv = lc.xy;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 0.0;
    float depth = lc.z;
    if (depth <= 0.0) return 0.0; // between the light and every caster
    float bias = (uShadowBias.x + uShadowBias.y * tanT) * texel / range;
    float reference = min(depth, 1.0) - bias;
    vec2 texelUv = 1.0 / vec2(textureSize(uShadowMap, 0));
    // A tap's own receiver depth, limited so a steep or broken derivative
    // cannot flip the test by more than a few texels' worth.
    float slopeLimit = 4.0 * texel / range;
    if (uShadowFilter == 1) {
        float sum = 0.0;
        for (int j = -uPcfRadius; j <= uPcfRadius; ++j)
            for (int i = -uPcfRadius; i <= uPcfRadius; ++i) {
                vec2 o = vec2(float(i), float(j)) * texelUv;
                float r = reference + clamp(dot(slope, o), -slopeLimit, slopeLimit);
                sum += shadowCompare(uv + o, r);
            }
        float side = float(2 * uPcfRadius + 1);
        return sum / (side * side);
    }
    if (uShadowFilter == 2) {
        float a = 0.0;
        if (uPoissonRotate) // interleaved gradient noise: stable per pixel
            a = 6.2831853 * fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
        mat2 rot = mat2(cos(a), sin(a), -sin(a), cos(a));
        float radius = uPoissonRadius / texel; // texels
        float sum = 0.0;
        for (int k = 0; k < 64; ++k) {
            if (k >= uPoissonCount) break;
            vec2 o = rot * uPoissonDisk[k] * radius * texelUv;
            float r = reference + clamp(dot(slope, o), -slopeLimit * radius, slopeLimit * radius);
            sum += shadowCompare(uv + o, r);
        }
        return sum / float(uPoissonCount);
    }
    return shadowCompare(uv, reference);
}
