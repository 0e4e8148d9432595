// Shadow map depth pass (te::ShadowMap): casters drawn from the light.
// Attribute slots as in te::Mesh; world = aInstance * uModel * position.
// The depth stored is linear along the light's view axis, the same for
// directional (orthographic) and spot (perspective) lights, so receivers
// compare like with like and the bias can be given in texels.
layout(location = 0) in vec3 aPosition;
layout(location = 3) in mat4 aInstance;

uniform mat4 uModel;
uniform mat4 uLightView;
uniform mat4 uLightProjection;
uniform vec2 uLightDepthRange; // near, far along the light's view axis

out float vDepth;

void main() {
    vec4 v = uLightView * aInstance * uModel * vec4(aPosition, 1.0);
    vDepth = (-v.z - uLightDepthRange.x) / (uLightDepthRange.y - uLightDepthRange.x);
    gl_Position = uLightProjection * v;
}
