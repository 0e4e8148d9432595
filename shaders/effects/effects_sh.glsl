// Ambient light from second-order spherical harmonics (te::LightUniforms):
// uSh holds irradiance coefficients already normalised so the sum is 1 on
// average; evaluated with view-space (OpenGL camera) normals.
uniform bool uUseSh;
uniform float uShStrength;
uniform vec3 uSh[9];

vec3 shAmbient(vec3 n) {
    if (!uUseSh) return vec3(1.0);
    vec3 e = uSh[0] * 0.282095
           + uSh[1] * (0.488603 * n.y) + uSh[2] * (0.488603 * n.z) + uSh[3] * (0.488603 * n.x)
           + uSh[4] * (1.092548 * n.x * n.y) + uSh[5] * (1.092548 * n.y * n.z)
           + uSh[6] * (0.315392 * (3.0 * n.z * n.z - 1.0)) + uSh[7] * (1.092548 * n.x * n.z)
           + uSh[8] * (0.546274 * (n.x * n.x - n.y * n.y));
    return mix(vec3(1.0), max(e, vec3(0.0)), uShStrength);
}
