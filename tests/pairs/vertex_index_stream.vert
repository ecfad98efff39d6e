attribute vec3 a_position;
attribute float a_id;
uniform mat4 u_mvp;
varying vec3 v_color;
void main() {
    v_color = fract(vec3(a_id * 0.0137, a_id * 0.0071, a_id * 0.0029));
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
