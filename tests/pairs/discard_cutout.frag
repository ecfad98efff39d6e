precision highp float;
varying vec2 v_uv;
void main() {
    if (length(v_uv - vec2(0.5, 0.62)) < 0.17) discard;
    gl_FragColor = vec4(v_uv, 0.3, 1.0);
}
