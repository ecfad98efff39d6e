precision highp float;
varying vec3 v_normal;
varying vec2 v_uv;
void main() {
    gl_FragColor = vec4(normalize(v_normal) * 0.5 + 0.5, 1.0) * vec4(1.0, v_uv, 1.0);
}
