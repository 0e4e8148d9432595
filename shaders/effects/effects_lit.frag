// Lit material of the effects (te::LitPass): Blinn-Phong with one light
// whose direct part is dimmed by the shadow map (objects shadow each other
// and themselves), an ambient term scaled by the light estimate and shaped
// by its spherical harmonics. te::Model sets the material uniforms.
#include "effects_shadow.glsl"
#include "effects_sh.glsl"

uniform vec4 uDiffuse;
uniform vec3 uSpecular;
uniform float uShininess;
uniform bool uUseTexture;
uniform sampler2D uDiffuseMap;
uniform vec3 uLightDirection; // towards the light, camera space, unit length
uniform vec3 uLightColor;
uniform vec3 uAmbient;

in vec3 vViewPosition;
in vec3 vViewNormal;
in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec2 vTexcoord;

out vec4 fragColor;

void main() {
    vec4 albedo = uDiffuse;
    if (uUseTexture) albedo *= texture(uDiffuseMap, vTexcoord);
    vec3 n = normalize(vViewNormal);
    vec3 v = normalize(-vViewPosition);
    if (dot(n, v) < 0.0) n = -n; // two-sided
    vec3 l = normalize(uLightDirection);
    vec3 h = normalize(l + v);
    float diffuse = max(dot(n, l), 0.0);
    float spec = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), uShininess) : 0.0;
    float lit = 1.0 - shadowAmount(vWorldPosition, vWorldNormal);
    vec3 color = albedo.rgb * uAmbient * shAmbient(n)
               + lit * uLightColor * (albedo.rgb * diffuse + uSpecular * spec);
    fragColor = vec4(color, albedo.a);
}
