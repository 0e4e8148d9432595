// Shadow catcher (te::ShadowCatcher, thesis §6.1.1, Figure 32c): an
// invisible plane standing in for the real surface. Where it is lit it is
// discarded, so the camera image shows through unchanged; where it is in
// shadow it blends the shadow colour over the image with an opacity below 1.
#include "effects_shadow.glsl"

uniform vec3 uShadowColor;
uniform float uShadowOpacity;

in vec3 vViewPosition;
in vec3 vViewNormal;
in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec2 vTexcoord;

out vec4 fragColor;

void main() {
    float a = shadowAmount(vWorldPosition, vWorldNormal) * uShadowOpacity;
    if (a < 0.5 / 255.0) discard;
    fragColor = vec4(uShadowColor, a);
}
