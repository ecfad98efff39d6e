precision highp float;
varying vec2 v_uv;
void main() {
    gl_FragColor = vec4(0.5 + 0.5 * sin(v_uv * 12.0), 0.4, 1.0);
}
