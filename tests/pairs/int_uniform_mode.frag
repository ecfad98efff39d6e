precision highp float;
uniform int u_mode;
varying vec3 v_normal;
varying vec3 v_position;
void main() {
    vec3 c;
    if (u_mode == 0) {
        c = v_normal * 0.5 + 0.5;
    } else if (u_mode == 1) {
        c = fract(v_position * 2.0);
    } else {
        c = vec3(v_position.y * 0.5 + 0.5);
    }
    gl_FragColor = vec4(c, 1.0);
}
