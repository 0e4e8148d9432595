// One colour, unlit (debug geometry, masks, the alignment test's square).
uniform vec4 uColor;

out vec4 fragColor;

void main() { fragColor = uColor; }
