// Shadow map depth pass: writes the linear light-space depth (see
// effects_depth.vert); no colour attachment.
in float vDepth;

void main() {
    gl_FragDepth = clamp(vDepth, 0.0, 1.0);
}
