// Lit, optionally textured material (te::Model sets the material uniforms).
#include "lighting.glsl"

uniform vec4 uDiffuse;      // colour and opacity
uniform vec3 uSpecular;
uniform float uShininess;
uniform bool uUseTexture;
uniform sampler2D uDiffuseMap;

in vec3 vViewPosition;
in vec3 vViewNormal;
in vec2 vTexcoord;

out vec4 fragColor;

void main() {
    vec4 albedo = uDiffuse;
    if (uUseTexture) albedo *= texture(uDiffuseMap, vTexcoord);
    fragColor = vec4(shadeBlinnPhong(albedo.rgb, uSpecular, uShininess, vViewPosition, vViewNormal),
                     albedo.a);
}
