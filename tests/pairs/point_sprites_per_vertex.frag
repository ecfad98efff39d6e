precision highp float;
varying vec2 v_offset;
void main() {
    gl_FragColor = vec4(v_offset * 0.5 + 0.5, gl_PointCoord.y, 1.0);
}
