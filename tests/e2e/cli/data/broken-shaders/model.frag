// A broken copy of shaders/model.frag for the error test: `colour` is not
// declared on line 9. render.shaderdir pointing here makes the model demo
// load this file instead of the embedded one.
uniform vec4 uDiffuse;

out vec4 fragColor;

void main() {
    fragColor = vec4(colour, 1.0);
}
