// Blinn-Phong with one directional light and an ambient term, in camera
// space. Shared by model.frag and, later, the effects' shaders.
uniform vec3 uLightDirection; // towards the light, camera space, unit length
uniform vec3 uLightColor;
uniform vec3 uAmbient;

vec3 shadeBlinnPhong(vec3 albedo, vec3 specular, float shininess, vec3 position, vec3 normal) {
    vec3 n = normalize(normal);
    vec3 v = normalize(-position);
    if (dot(n, v) < 0.0) n = -n; // two-sided: back faces lit like front faces
    vec3 l = normalize(uLightDirection);
    vec3 h = normalize(l + v);
    float diffuse = max(dot(n, l), 0.0);
    float spec = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), shininess) : 0.0;
    return albedo * (uAmbient + uLightColor * diffuse) + specular * uLightColor * spec;
}
