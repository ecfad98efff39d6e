precision highp float;
uniform float u_time;
varying float v_wave;
void main() {
    gl_FragColor = vec4(v_wave, 0.5 + 0.5 * cos(u_time), 1.0 - v_wave, 1.0);
}
