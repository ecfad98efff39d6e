precision highp float;
varying mat3 v_basis;
varying mat4 v_frame;
void main() {
    vec3 c = v_basis * vec3(0.3, 0.3, 0.4);
    vec4 f = v_frame * vec4(0.1, 0.5, 0.2, 0.2);
    gl_FragColor = vec4(c * 0.5 + 0.5 * abs(f.xyz), 1.0);
}
