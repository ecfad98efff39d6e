attribute vec3 a_position;
attribute vec3 a_normal;
uniform mat4 u_mvp;
uniform float u_time;
varying float v_wave;
void main() {
    v_wave = sin(a_position.y * 6.0 + u_time * 2.0) * 0.5 + 0.5;
    vec3 p = a_position + a_normal * 0.05 * v_wave;
    gl_Position = u_mvp * vec4(p, 1.0);
}
