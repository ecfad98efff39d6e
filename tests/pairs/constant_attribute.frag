precision highp float;
varying vec4 v_tint;
varying vec3 v_normal;
void main() {
    gl_FragColor = v_tint * (0.3 + 0.7 * max(normalize(v_normal).y, 0.0));
}
