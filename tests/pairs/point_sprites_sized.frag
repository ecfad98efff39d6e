precision highp float;
varying float v_shade;
void main() {
    gl_FragColor = vec4(gl_PointCoord, v_shade, 1.0);
}
