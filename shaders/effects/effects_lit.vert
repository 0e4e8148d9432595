// Meshes lit by the effects (te::LitPass), the shadow catcher and the
// refractive material: model.vert's transforms plus world-space position
// and normal for the shadow lookup. World = the marker's coordinates:
// uView is the marker's modelMatrix (world -> OpenGL camera).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexcoord;
layout(location = 3) in mat4 aInstance;

uniform mat4 uProjection;
uniform mat4 uView;
uniform mat4 uModel;

out vec3 vViewPosition; // OpenGL camera space
out vec3 vViewNormal;
out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec2 vTexcoord;

void main() {
    mat4 world = aInstance * uModel;
    vec4 w = world * vec4(aPosition, 1.0);
    vec4 p = uView * w;
    vWorldPosition = w.xyz;
    // Exact for rotations and uniform scales, which is what models get here.
    vWorldNormal = mat3(world) * aNormal;
    vViewNormal = mat3(uView) * vWorldNormal;
    vViewPosition = p.xyz;
    vTexcoord = aTexcoord;
    gl_Position = uProjection * p;
}
