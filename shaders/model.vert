// Lit meshes (te::Model, te::Mesh): attribute slots as in Mesh.hpp.
// gl_Position = uProjection * uView * instance * uModel * position, so
// uModel fits the model (scale, axes), the instance matrix places each copy
// (identity without instancing) and uView is e.g. a marker's pose.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexcoord;
layout(location = 3) in mat4 aInstance;

uniform mat4 uProjection;
uniform mat4 uView;
uniform mat4 uModel;

out vec3 vViewPosition; // camera space (OpenGL: x right, y up, looking down -z)
out vec3 vViewNormal;
out vec2 vTexcoord;

void main() {
    mat4 modelView = uView * aInstance * uModel;
    vec4 p = modelView * vec4(aPosition, 1.0);
    vViewPosition = p.xyz;
    // Exact for rotations and uniform scales, which is what models get here.
    vViewNormal = mat3(modelView) * aNormal;
    vTexcoord = aTexcoord;
    gl_Position = uProjection * p;
}
